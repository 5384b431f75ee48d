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

rng: 8531983365037915680 18338261289823680618 4925651289454279940 332971360136714885 3474104481658495430 10072748310942759522 13404168790956413036 8413525865704572276 998740497109863276 4358763060400882668 16459072894182042759 11132455276598294045 15216415772844961052 21772259295820921 2693794714725759541 10604015887041489111 3253092893932514733 3400495836577246392 5869046218528330473 3713504110246037073 3247861189690028085 8071781693843109195 926115678846087971 196889456719794768 2682739877963044248 14940297120065918922 1686246356852954540 17154516302027455182 8926154243772562998 18412550849543171997 979386409455197559 6477241127382044563 5564277585164654620 12853390107691543550 8918931642000182753 519874337644439492 6610477247765222066 10472281449249809779 2884693689410744115 5187818119663793325 1699461382348647495 756987924572211279 2298000479059356710 10664204242875527027 1502604902044925695 6924360549886522104 16620819129555140940 10260758428691294772 478986360033178257 4789455870282152476 1972607330415593752 3231899110193431537 2035890072720808983 7583667974800230511 9979048045414609081 18328303835864408407 15027100198534793101 5686930117193825221 14652605541077204227 7202475383893482955 11526132918997480403 3254216707131790026 3604253215285837544 7988356113602152847 15744232352866303070 3232602291652241253 11749934853237187586 11107418168829367733 7175859791131680384 4478655643966447390 9232871850101544335 9823330889966973453 4743200546901578327 15840219625493690549 6653243952887119853 17303363575950011502 8073595495270190332 13820780127651706658 18327012329808146711 2837619644582237188 16165164398850669700 9052015959048156098 11767477330265060473 174713571636213209 2832659125910802532 5531820686136101983 10829028246871310361 10808362049794007822 17736129310591692795 889578812773416496 11226600523666541064 16793207803628993789 10647668250017253984 7134799009214676581 4525985640740689261 11985105567662992068 9035534831966087030 18199727418806740585 5654526273135359284 5571910328358045703 16840533265387088359 12464782996062610707 11608577187457749547 1725014636323739743 11870998001138266294 1619979782038574838 14783872011935052537 8168933567968686158 12230804346782900968 9056802055667527081 12307465456238498950 15441276605898800663 3277190872329701067 4188111302640441449 10361792512602589835 7242471936680742431 14639973916693027839 243212781705847994 11429496485094546289 13513015219261415404 9052758932556188656 10720870374312049951 16077207691602314871 13084662754449802656 784304546566991583 8188651274040934987 6617163378964666402 3557780775934308379 15884232710290528949 2097441877021440673 17647611011944776913 10406635527831383428 6991301649653263279 16397108549067272670 13254023191607321550 16081388788264566851 18043759951119693874 14725560536883742936 18398709158824981064 14695259902257227124 4991482860792604071 13192240856130371095 5650738269028903306 11890861636496798640 10559517781191188739 6600780953524149839 882246730895353584 10289207599064295377 16044673485814683340 5619484122996775718 1927833628701021392 1309528925764615717 2494456834711109097 18246882043384834742 8646213695471239944 13713775549884193212 86212356753953851 4020221143053145744 6308532325773079929 16488487284850018497 12559419157486262416 3607806111596067571 15838822629095278916 1847441451155079034 17602472042075250585 17244766552767492722 10333571380027660665 1682994485425884690 10126167060773756428 1274801172904351247 16621724189983201044 11236387805761726555 15087801586205379875 17128754334121476865 12903144106530254589 11994303944359349889 10495474131995226855 2876476071825853466 17952107099938631168 10860657304506794506 14004796040743166387 14926620445675904327 16043829176360453173 8723853487592771715 14608288967830728295 5157682975007889915 13922072393600087477 800611657036248217 4197608417338876229 12924416523778882072 3394868394769835939 1199509205309431624 8652087264061367387 10259151345863103739 3856106341192950083 11566970671702870479 5417388551073882531 14512966806350806687 12976836828191656079 1736908734742537222 5738563488275973075 535446563014930856 15831894621243019870 11180898018952565750 9222328494352069239 17354764548438871234 7188973714991703183 7998110657025465525 15303684180446046634 7053503432967825036 16230315660430794142 13038288617418290184 7175777198258259621 12418246946589295816 15889658640014034330 168909381074867260 14739348379799972930 2523719056022203105 15954153037179541101 10973499146219507144 15190962144242856894 9998221157236283377 11239388218236145308 3402082936457625786 143245781071622155 1316559883004622245 899666221086473177 10551673004188505475 6556176128091541764 3337306796762008430 1716244282802116948 3948718256042406711 6734025290473639945 2448648478414801209 8496118782808293715 13133247690117238411 11390187218203446932 5585649028167167267 10867370237407233645 15687550273811847569 7155017937167120698 9778320099265705792 2623881368595395749 18379804836649311569 16253615574685935549 13405621999624142633 13132048685087673655 1086830405523822028 9771822063177179934 9954845637974530826 14540815663475215215 7519687824161818889 11524490302300470767 8531722815818637454 13004937402848448224 10084042734446557323 3514891764071420396 12965572762754357789 15523846161263920841 14650961125081861102 11643149810162875060 8374144256400252224 1418757820906856523 6198695084748257753 17814699242649325446 16559174107474751082 7379526848081397073 9638003805112504973 584487138470456744 2045571060055229788 7668472278983793884 11143719232557001516 5832807649287018820 3694218439208649668 2108070886771502415 13003671573322825635 13161238760535904688 8164288133159307036 16125994254556731724 7478277750499115931 18438351257415907997 12047408036095604562 16528253149275241527 15662727048709831314 3321244740255656895 10928268621475572807 2390234865864553936 7960412123590303239 1987349343231090376 6217650455067080640 13742149161578751571 17673485897923881749 10743744089344905735 10120224476791665052 15859994738677159634 6922698921920398048 106100293200357373 9118083879964540389 1398412151157157514 18270705221541305432 10229843954113546665 10650610605225250566 15514270025419689538 4252156020588700880 10327522711552702626 2655340448967354535 17656711212193970605 1473542766604502291 12798061814958895979 4305602835288399118 1076989881261375514 16694067458077157036 163
next_genome_id: 10000
next_species_id: 202
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 6, 23], [11, 7, 25], [12, 7, 27]]
  splits: [[0, 7, 12], [1, 6, 10], [3, 7, 11], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.384049423071512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.352211614898385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3532691509147714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.50609427707456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1968661489432377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00666089704963696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.853897802768889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.941128014634377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8337726187958743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8322588733726384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3562921481953074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22187325925805546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15780339095080012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.992432848308201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3050207645510916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27449342770073104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.437756961973397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17364547296630792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9670869937502606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2408366842082377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4264312955010369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9901295263459082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.941128014634377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17981294012561833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0256279024483757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4410133616865626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17134725993756428, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3981483975673972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.769786278611152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4614421797864818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.640984210896325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24951699645271058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.018693831586239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1553173105741389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0697282039656195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9418199061128913, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9252535908741628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33174483933950116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8387284202817016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6210476687587101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2797737086607786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5404225564686223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6371741101020034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6955866966263214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18660492812689056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2467099097493937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.729777441418018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4979662787998453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8403665830446818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6873257969439751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.575490990144664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3194811018073589, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23893861419917278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1553173105741389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5931233004235583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9127558939447807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6618901450079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1086815174966147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8362447502447776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31841634732939805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9702450185083484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8387284202817016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8943300497540003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7525838651383254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.941128014634377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7294006892816733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8457047784604317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8322588733726384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6409697590003719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3632049927114536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9418199061128913, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3849673520260033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9525684246193349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9127230736483485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1991350733136876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17364547296630792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6618901450079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0136160859197758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6496016676559716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9143524087606563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9418199061128913, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9252535908741628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.437756961973397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17364547296630792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.435577938772033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1995415744484008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8322588733726384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0798504294117053, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17902463211678832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5882040275898295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5190821129231739, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.020080367493831325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.080178699230636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06000733639422118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919756714119147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4074130319616725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6154487053984742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4070543507294506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4471979784058109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.214027359825811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4611163457048445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06000733639422118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011670328093280946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5106029078578515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5743756770234034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.245978674906784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04921745488975965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5860231044646302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1317376453181982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9432870653870764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.080178699230636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2837220757369185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4701325415736973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12814027034532166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23795067403139625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8602616288041862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.264665837443023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9368605392101944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0376938501357442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.671489792543793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1818106809571805, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9198339670195987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28983566955401086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8319366851984257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1936518756055871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919756714119147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4074130319616725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6154487053984742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7791229081101556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4471979784058109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5860231044646302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8001287532183128, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3123241214321983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.496869175355584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06000733639422118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6056335755799367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5106029078578515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23795067403139625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7791229081101556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9263293740109754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30465882922201026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2946184116507759, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5860231044646302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8674381357767416, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07482594155666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6056335755799367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7984670119688999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17984568095145753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7791229081101556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6060606178087629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5592135069657639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22335604942877815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919756714119147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02201296785132345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5887817854953206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6395297620303197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.878012949768898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.109547821121299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.11333375572447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.471925983396669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6665867153060503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9086893355437998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10571589777481605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7151261617718156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.331851231637704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1946402232452908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40957080925602685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.878012949768898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3108508900671767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.548959623395869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.622983911473005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2028345548430108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.199309545518504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0134934282833332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8773596436844056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.331851231637704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6418245569585492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.74637228708019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.433605258366275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6443866294202245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.548959623395869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4284332148264618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9460939586185977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6097490533391854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.675035427832695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07476729823683581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7572197416522577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3109485648553747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6129217368676427, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6418245569585492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.079136714331627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6443866294202245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4456987206341305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.548959623395869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0471956655506567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.989376247039819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8957341955789316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.189455119397522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4378780626341685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5902215852491364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7572197416522577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.109547821121299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0827008448356106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.627504147989299, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5282616638091997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6418245569585492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.079136714331627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0554195749488047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24105901872609867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8935801051334704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3370494640123614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2802929022163154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.331851231637704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5203907903763205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46431844653600807, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.878012949768898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.055509152130006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7229816321678137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.063254087541874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5922554731025962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.331851231637704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4045999870035373, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3128390670235061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4180044552033937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.878012949768898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.548959623395869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1407362242952882, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.109547821121299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2286036624428927, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7011922227372285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02500346353942623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2385897241832504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9550336838588307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4813401677006044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22264783001137167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1607581632484854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6443866294202245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8361482185804228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4984725019336382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6097490533391854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.189455119397522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5169645341451383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5969308085842709, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6418245569585492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.079136714331627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6443866294202245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.931127730356285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5364656944553212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.069534099205821, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9460939586185977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.194625505748856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47131595542424376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.189455119397522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6239933109234026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9295902188802552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.013584384224042567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5291850829473779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6129217368676427, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19102955290896606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2625547014389893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.079136714331627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14398875115465937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.449498978851927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9351409576724325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47131595542424376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.189455119397522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.675035427832695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0381019529449182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7869644332285075, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6580462493413861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9295902188802552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2501057508604894, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.280860499467928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.031045399682803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310087114458877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0740590294407526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8189539739056682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1813687916990957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8805700902059256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.109547821121299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8859826596154353, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2148012219861963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.657289276143414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6619467154180887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.658092304260976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7717125134090554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7738680318361931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5084997709404234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.361432615541346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.878012949768898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3108508900671767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3643960327768252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.622983911473005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8014555213249794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7783121418525454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6946041280669442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5902215852491364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7572197416522577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.276061191254508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.361432615541346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6203077828380273, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6018045220973258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17067893552640845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7666018327942695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.19061780334634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6321719150846281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09796700205706799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27398531412731536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4250195507018665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23736807411283561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3225166501714325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.028800078405929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8931839047475134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8011750846988314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642972678770446, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7030449989851015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6018045220973258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09253619843402228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17067893552640845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.26576781476984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7666018327942695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0251610338880877, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1604196527784325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.1179014450926115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12977169414122608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7110631834132353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38904974090861655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.042552794425564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7381288867245988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.356719003444497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5468494518514064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6038380167548936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533720662737659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42260761774689315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0574741034776327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5736102193169432, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.459629795558687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.047120079213487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5625369753945993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17067893552640845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7666018327942695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14330606710112548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7018450116151977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7668656562961546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.888258790071662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17067893552640845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6340344613147291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4411811561964025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3933729588250552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4208205625433123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0049101498378783, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.481929447362464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15841028185287892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6456181093042341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3453311185805228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0236522857316124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7739944080764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5610339998369815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.51871689197074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6321719150846281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.074853012732612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011154901866920808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1597336875301472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.888258790071662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896340591316754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01871285625023919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.250860919702463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9246393432858397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.562256625642786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.028800078405929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.030077857250759066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3795374044603825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642972678770446, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1604196527784325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5576935519396518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8248768388614651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.074853012732612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4449235365791609, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7110631834132353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38904974090861655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0285045905940815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6418465059453689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.356719003444497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45688435015446094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6038380167548936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0574741034776327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12655057411798026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.074853012732612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12977169414122608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3179322218865057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38904974090861655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0285045905940815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.356719003444497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.003453125876094143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5610339998369815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5135316258182521, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9352568755339046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5687839294828423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.51871689197074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4691179617419996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0866544244477372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3245681403901917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392065792791513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2570309632925603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03354647867718974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3258657790219254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4400189030446918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5036887087955177, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2578308540609937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.011154901866920808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.888258790071662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2169011723353917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17067893552640845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5303939159877018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9246393432858397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.318183683646781, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22163362599193248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3432192255055693, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2976028608560493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6321719150846281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.074853012732612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4570403308081343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7668656562961546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.888258790071662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01871285625023919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.086670387498409, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7381288867245988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.356719003444497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09302168238093422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4406083951789643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.237876420546031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0574741034776327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642972678770446, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5757057551977433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.51871689197074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6321719150846281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.074853012732612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4205420144818573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7668656562961546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.888258790071662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896340591316754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03423673834807204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9614815124568747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.457099319611932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.356719003444497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.028800078405929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4208205625433123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7728946838594506, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5758238126082812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21378980680257198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6665629058654645, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3928566712449686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.103016523470795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5749300871752706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7964064874950783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6990370597940229, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25396176625232114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.609775106164464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21378980680257198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25825441474691435, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0138518557359797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8452637106179405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5749300871752706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34114290120815394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1021971725671957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.609775106164464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7666782224132961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6345014983183834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05232463124906506, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0138518557359797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08163472306537312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1634079072199437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5749300871752706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1494591208732732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3873013240423724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12814027034532166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.557194970130971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2912501801841363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8672964610456795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3088056663990344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.609775106164464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9536769167612104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7295616535589116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4392184100767735, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0138518557359797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18182667964970234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12594634776356883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11839242769641234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7921357175941983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7385029387964365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7508521736465199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12814027034532166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.55891337557317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8672964610456795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0339874974589485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9522745182059612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.269878366594772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7584982249513648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0839945977510035, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8418979698447384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1220242415680446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.844577061879872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.791092039175563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0825486504618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5081266537924147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08964533784371487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3541231804091596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.211678883763246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2884237710405855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5319061777821328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8153810174551139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1326630829176854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24495376146120384, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.860188461359278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09250432249858864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4978730526325967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6109981864925054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5749300871752706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.181422517160792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7385029387964365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5521019146283614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0608884487313873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3541231804091596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2912501801841363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8672964610456795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4812652987231143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.967370542567749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7256641888203224, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5581180491635405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3843154809838142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16702272798698803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7385029387964365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7508521736465199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4632493991625544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5758238126082812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.967370542567749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6665629058654645, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7779136612897243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44895122335208404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7964064874950783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12814027034532166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6990370597940229, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.546371951828527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8583655054400787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8672964610456795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3088056663990344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.609775106164464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.967370542567749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4392184100767735, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1738140158219528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2303625692249438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1750038989678142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3758099922529541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4720285461499554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20530086524074495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5728666194744216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32172917343179097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3546653960477399, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7059942570056115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7736872046169974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47371033120691053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.456312635358043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6460163165882169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.502853306715774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.568156238910025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5460155066184464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7870531888831824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3203469637195805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5372483989348246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07460677990072856, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25586343231038217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8753058892130141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.500554237910899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5317924984411571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.122730350811029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0463947369972075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4991925691922252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.761621888546836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6222194507204044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4759196302700572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5941890409931123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3045451976851873, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08401140018371311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17741198670463354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01561188468912822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3843252687537779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5519810987413765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8143970055830495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7742578882545454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9391257486254108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06272104136290063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1550477253926477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.507430130737567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.476546706741565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07308469427749789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.035163235979572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.021918886124247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0861616857667839, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.133343609116052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17907989802796304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9343328998710527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2479646346886908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6664725253212916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6049974255216237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6283755207473105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6352171336790272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.512004509569615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8145581969935587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0450879578260412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5081308357317176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46130481644984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07687942519012936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3170218732998998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.820068199283738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5216583091232572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.195698791596044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30933783209115945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2914888962710627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35139526581577246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7299715911796876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07715580225911584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.168390658589035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7855050388834477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8177446962134659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1875609072098985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.313097761899369, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5423175314509338, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9902590073353537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29514860322302283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2129376879470914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7541781306977335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3159698612064215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5199797139386402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2666422726282254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6305112212284982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5967160687524586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22768277005842008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4907080323650446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.023467960681729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6637165701341459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.130670745274132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.6817346436518035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4769848324336608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9778651709559448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5827986501493453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4395704486577361, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7656822504693619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9044249770492225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.125827904170152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.054812916525808164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.327115393685458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7941973291096844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8158092713783713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28397236402913684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.717213225873877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.292113351794841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3715032355302782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4075153624228594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0058046006251995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3566131859497763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.983386739735602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24339804838629475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4256367022799335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07382201077607226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0325662405702993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3007131194260533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3199209777495136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16159938129161847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392509490508482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.540848631087355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9509915475980201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8551014454388604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4839070228359801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7317744045687326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6858206862620724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10741330794519338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5700331535530865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05709851856724085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.348623872955706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31528576234473116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.99625570026793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4704423578924592, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6537043739752195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4052820111221709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7967462980419222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.024016318774844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.015796955799485674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.902407681716481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47629708669072324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5044023160854471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2276005674041905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5229068049591001, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.110971817813499, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.038711159112396865, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4133410248922422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.154724978067327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.332107048605829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3850754647751535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3241867378217713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06889043334000589, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.996467479004021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7042104627257806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6991632056119723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.165593134063812, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9556706710882086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9476161701936909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6812212372656883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28333732035884507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.351722271496533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8806706387556529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.632491662583204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.92385527818266, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.549795775097698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.036314464113716194, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5061466068385789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23047295778830668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7818235493612193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28813438184116646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.021516656110867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05316313678410023, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0974574737376637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14451866010233302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7142954307938983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.560344581125728, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.275213822157172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9544295132724228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5639991647066427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.9672801514927665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6275747138568764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.75989358084064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2032464493301647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2853760622015376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4549590026791457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4275943234178102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6128209771916124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.997128776460945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.530126634040999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.272621948097485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.285819760866101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.232330483017588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07956801368899954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37033223280125355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8349293137971419, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9971189272268457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3424301386829924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.173192429120156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6666879781806794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.406677533906999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5661177151687142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4103512446032526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2983932394472233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0608775396282168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.403785421593327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6279674011574132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.495319614532088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.730116853788211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7849857499205626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8412334362295217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.166106041682877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.915546946334929, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9654968600280003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04840391874823832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.002327785351839, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9974199935850803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1527861832676916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.70398926731607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3587372542694261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3167407547355252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1491202938768166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247149839655453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5838854962879563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8368150237831736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11014553401789895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.166217084423843, enabled: true}
species:
  - id: 63
    best_fitness: 10
    last_improved: 39
    created: 38
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.12938266444302, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.25414869082874747, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.308983246859734, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12686253594624478, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.22449138927968593, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.22929817879109304, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.08187740898517926, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7288010709775743, enabled: true}
  - id: 164
    best_fitness: 10
    last_improved: 87
    created: 87
    members: [9913, 9915, 9919, 9951, 9952, 9953, 9954, 9955, 9956, 9958, 9959]
    representative:
      id: 9898
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.934764970082883, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.867664379375576, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.015227237831218599, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8411073958320426, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.343100330549529, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.6715355287235245, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.571842796771902, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5758238126082812, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.21378980680257198, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6665629058654645, enabled: true}
  - id: 182
    best_fitness: 10
    last_improved: 94
    created: 94
    members: [9923, 9924, 9925, 9928, 9929, 9930, 9931, 9933]
    representative:
      id: 9861
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6418245569585492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7231237540288288, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6443866294202245, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4333279709685516, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1845342505680185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3300384406508239, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.5476116716208645, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.47131595542424376, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.675035427832695, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.27791627643992156, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.04905994609772857, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 183
    best_fitness: 10
    last_improved: 96
    created: 94
    members: [9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9966]
    representative:
      id: 9858
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5286254435745188, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.074853012732612, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5411811140196109, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3739504062379294, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7845375551992906, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.01871285625023919, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.659346302418017, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.5658501864710552, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.003453125876094143, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.455683649279715, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7133364336418868, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.0574741034776327, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 198
    best_fitness: 9.940541955499565
    last_improved: 98
    created: 98
    members: [9920, 9921, 9922, 9926, 9927, 9934, 9935, 9936, 9960, 9961, 9962, 9963, 9964, 9965, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9828
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 199
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9957]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0138518557359797, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.34270586262314384, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2423024998272315, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.18367547122909766, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.215920549140769, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1721555623269133, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7508521736465199, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.04354469680145545, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0083955711899455, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.578569770410692, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.381632298949929, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.5908785568415387, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.8672964610456795, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3088056663990344, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.609775106164464, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.967370542567749, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.654495814442458, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3776324244018021, enabled: true}
  - id: 200
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9914, 9916, 9917, 9918]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4611163457048445, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.06000733639422118, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.011670328093280946, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5106029078578515, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5743756770234034, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.245978674906784, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.04921745488975965, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5860231044646302, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 201
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9932]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.19102955290896606, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2625547014389893, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.079136714331627, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.14398875115465937, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 5.449498978851927, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9351409576724325, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.47131595542424376, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.189455119397522, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.675035427832695, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0381019529449182, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7869644332285075, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1131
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
history:
  - [0, 0.996850722406957, 0.010061335194037332, 0.0991793282110583, 0, 68, 4, 6, 20, 0]
  - [1, 1.8294266266746098, 0.04322702659400829, 0.22661483062142143, 0, 190, 6, 6, 20, 0]
  - [2, 1.8294266266746098, 0.0371111718654863, 0.20118783112090322, 0, 200, 7, 6, 20, 0]
  - [3, 4.0558342455350385, 0.11530722404474775, 0.4910573658266737, 0, 345, 5, 6, 20, 0]
  - [4, 4.0558342455350385, 0.1306830205556791, 0.5444263399153102, 0, 400, 2, 6, 20, 0]
  - [5, 4.0558342455350385, 0.18645643192173034, 0.6983358598836676, 0, 500, 1, 6, 20, 0]
  - [6, 4.0558342455350385, 0.15733402962210244, 0.5730618123495654, 0, 600, 1, 6, 20, 0]
  - [7, 6.6680553132926415, 0.2821738966534279, 1.0487317239555516, 0, 777, 3, 6, 20, 0]
  - [8, 6.6680553132926415, 0.34523587153249935, 1.1064858597080438, 0, 800, 5, 6, 20, 0]
  - [9, 6.6680553132926415, 0.24400646225245354, 0.8857376804833382, 0, 900, 6, 6, 20, 0]
  - [10, 9.170720959545596, 0.4045776692745184, 1.342261714607672, 0, 1093, 12, 6, 20, 0]
  - [11, 10, 0.7684935253306533, 1.9543962664204018, 0, 1131, 7, 6, 20, 0]
  - [12, 10, 1.3607587320238226, 2.480550178894415, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 1.2458788458332903, 2.475145461088435, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.6141857918686856, 1.7390413645643, 0, 1400, 5, 6, 20, 0]
  - [15, 10, 0.43740683566661254, 1.3694218608068545, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.8082634577596411, 1.7908956335744175, 0, 1600, 7, 6, 20, 0]
  - [17, 10, 1.216178707320352, 2.461887249519566, 0, 1718, 10, 6, 20, 0]
  - [18, 10, 1.1647614627297391, 2.354143313388302, 0, 1802, 3, 6, 20, 0]
  - [19, 10, 1.5247102994037471, 2.750097205752456, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.3277455884275893, 2.729030484472036, 0, 2000, 5, 6, 20, 0]
  - [21, 10, 1.0670778099463516, 2.362697714269788, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 0.9973403336237264, 2.196107447524666, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 1.0240819092771567, 2.22839386588403, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 0.8209522809528014, 2.1095664906709457, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.9017044634904441, 2.266118859136838, 0, 2500, 10, 6, 20.01, 0.01]
  - [26, 10, 1.0930180361066262, 2.4780919017912937, 0, 2600, 10, 6, 20.09, 0.08]
  - [27, 10, 2.1235558543485356, 3.107699815693052, 0, 2700, 8, 6, 20.01, 0.01]
  - [28, 10, 1.1652715920614818, 2.6024053924319985, 0, 2800, 4, 6, 20, 0]
  - [29, 10, 1.7176171587356344, 3.0491517348199633, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 1.7001845952912717, 3.0197999887012354, 0, 3000, 3, 6, 20, 0]
  - [31, 10, 1.493176089236761, 2.9123100658700007, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 1.3596408749635922, 2.818129944684205, 0, 3200, 5, 6, 20.01, 0.01]
  - [33, 10, 1.671630009757757, 2.9251060769842385, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 1.536351412954884, 2.8722820395452255, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 1.9441719222808833, 3.230484469970671, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.7488166680017612, 2.988257077758122, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 1.5270900465050343, 2.897626249334543, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.2440771954532488, 2.5507671912456797, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.0721593630888029, 2.4491034074121134, 0, 3900, 11, 6, 20, 0]
  - [40, 10, 1.9895081460431032, 3.4157861515082204, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.222871581239357, 3.5775420827011457, 0, 4110, 5, 6, 20, 0]
  - [42, 10, 1.1818670297073042, 2.5841365728587222, 0, 4223, 7, 6, 20, 0]
  - [43, 10, 1.9040041226472417, 3.200515414286066, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 1.5078971815689248, 2.5550652979687523, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.381478986774831, 2.671953225421174, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.39408278859333, 2.6991707937659557, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.3459493726298684, 2.773876605671973, 0, 4719, 8, 6, 20, 0]
  - [48, 10, 1.5801364948236298, 2.95457289089814, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 1.2885186412895009, 2.6077602850503294, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.2766172319100684, 2.7248581137170826, 0, 5024, 10, 6, 20, 0]
  - [51, 10, 1.0835822125019603, 2.4467770595311054, 0, 5126, 9, 6, 20, 0]
  - [52, 10, 2.229893251380213, 3.477117320593376, 0, 5207, 9, 6, 20, 0]
  - [53, 10, 2.0632247546372673, 3.629206298756674, 0, 5308, 8, 6, 20.01, 0.01]
  - [54, 10, 2.1742003714266267, 3.710406245791369, 0, 5408, 9, 6, 19.97, 0]
  - [55, 10, 2.3562092549562537, 3.354261839258078, 0, 5511, 6, 6, 20, 0]
  - [56, 10, 1.5402900975028777, 3.0790775248421, 0, 5611, 8, 6, 20, 0]
  - [57, 10, 2.4866008232661394, 3.537933266001564, 0, 5719, 7, 6, 20, 0]
  - [58, 10, 1.7592613712708391, 2.9438664117308577, 0, 5809, 10, 6, 20, 0]
  - [59, 10, 1.8565828627676382, 3.269527202281795, 0, 5919, 5, 6, 20, 0]
  - [60, 10, 1.8879793217052632, 3.256181698362408, 0, 6000, 4, 6, 20, 0]
  - [61, 10, 2.2482682543810157, 3.360746374431551, 0, 6100, 4, 6, 20, 0]
  - [62, 10, 1.8646951845754653, 3.1744858895460366, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 2.5406171397148825, 3.5272912571510027, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.2704523589191945, 3.449489114530458, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.6357865908465197, 3.547151938680804, 0, 6500, 14, 6, 20, 0]
  - [66, 10, 2.447033798465907, 3.6446649751012345, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.6115459259686666, 3.8474173527040927, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.169557012654797, 3.752462411610634, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.7631568878731856, 4.114624116868675, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 2.6033878473522547, 3.8885454460155766, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.635363919722214, 3.906032768080814, 0, 7100, 10, 6, 20.01, 0.01]
  - [72, 10, 3.035851001741666, 4.054151367520543, 0, 7200, 7, 6, 20, 0.01]
  - [73, 10, 3.1244795736742583, 4.102052923145202, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.5259439205144423, 3.996887566546055, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.9321850824589557, 3.332574671625389, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.554707440447997, 3.845060087197841, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 2.320962562760921, 3.6336170493731554, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 2.368408487616355, 3.5322556456843266, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 2.165730239797181, 3.6571956558361483, 0, 7900, 11, 6, 20, 0]
  - [80, 10, 2.3211318860229544, 3.4298501632503338, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 2.830591382223062, 3.6088516214730473, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 3.2198977353948446, 3.934172345543353, 0, 8200, 11, 6, 20, 0]
  - [83, 10, 3.149845472071809, 4.074341328230102, 0, 8300, 10, 6, 20.01, 0.01]
  - [84, 10, 2.6413137921219487, 3.820074149679348, 0, 8400, 3, 6, 20, 0]
  - [85, 10, 2.518755002590575, 3.6631294963835406, 0, 8500, 3, 6, 20, 0]
  - [86, 10, 1.9192379639902801, 3.2860106468659, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 2.223131396243173, 3.275375679685107, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 2.36211359653369, 3.4011350811596794, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 2.177867694704132, 3.1836662045936004, 0, 8900, 6, 6, 20, 0]
  - [90, 10, 2.4437951230076593, 3.578972872971298, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.9467819120870131, 3.352848039423558, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 2.261100169310786, 3.4253689838032146, 0, 9200, 10, 6, 20, 0]
  - [93, 10, 2.4927484315727892, 3.4491527999599696, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 2.6872705773396577, 3.8006468312621484, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 2.724769344187337, 3.80430866784293, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.554066645829629, 3.566710008187306, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 3.289294373834041, 3.994170461292128, 0, 9700, 12, 6, 20, 0]
  - [98, 10, 3.048062822529241, 4.083104629278352, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 79a7dd40a0ca05d2
