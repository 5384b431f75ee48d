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

rng: 14599131658390508001 3161561793477611206 15486048735571456526 5244100733131232178 3778703460202142217 10174051570211953058 8913524398741410045 16922040069222127150 1986079379970047936 6663842008844022748 7719372692601861403 16548825509976471892 7387092465405303715 3032007447841819356 16427334411290799107 8582446952102308720 7136305355764512124 12939528784423883556 17493875534019422979 14666025512299134068 15110273537598580205 3219900977569195234 1314180639234238161 9037730436862694304 6165527651517545076 12681731751468808708 11670006436704484475 6843971227052744949 13176081787112461682 7392916519177075019 17292228537174477501 15768774174794223649 18383089367417778466 7393452366500754073 1415428414458113991 15045230215943653277 177277336207042896 5138864428216689657 8358276545898721828 14411637354956113205 4007107711074861122 13108186473893855396 12409184100034576220 155836334548546844 3369311047390481306 9885436603872241254 5964427457581612477 1608943679612615733 12515345162679153012 11476750641261156147 18345552657464388354 17188129234245013226 4183587386065277308 17949332135023156588 17607410269802803126 15051450049266010254 5582679926004836720 3032063661385056890 3184610128179185147 11952579622413739413 15798112140359357667 9150060355423247874 1494155292109113079 9680261620406242068 17573184564350405200 6726840007247213824 5181116707393462105 12285831549461846132 2107867681232176559 17907319879112915492 7600017803124873312 14521273940118822546 10363800604401233824 6739283574784183199 10338378848292516081 10797928551827870201 12924149789388894209 5746717851746322599 16662737516873774918 9756154014906818027 11731284014649365859 7624954879839848612 2307150431216941320 1253174366343792482 4568719184868155738 6405162090694013981 7644531406991597294 8299796133862974393 2842934785461135031 167977963925901520 5442558648794939087 17487581626981795968 2328597869789028818 2234212008305425225 823387953675945488 6690543961742276084 3764543734283735005 18001604403905548034 15187683292538045740 7201802939876713609 9678608233584669512 455139554077227768 5793350962322280049 5859709475787414345 3686706010885739332 6720699296059383334 13184603747423016780 513464234079448982 13198683752528664163 3650156228928626062 17533461896793952815 1067311491285328484 4312787863311858479 13744542851905375223 9985878289551711681 15702146216287208245 13025578595095034316 1713529666557736680 17023134755689712146 10619178226743152009 16524030475381718281 12939438055023668819 11588115083476256313 17295736042785083992 4840148297230188479 5396845929310550801 18439568183777304958 8536882662558270680 704323621427886210 6983825746441340065 4158156252815406960 11322056920625570038 3026845849816477280 255306499578389599 13273195487493770027 17846715656273911775 8722687231400804418 12106874239942293031 12439234486772683409 10746399062697673824 2842045362188606765 10416037615376903713 13935225136436058096 17184565515208146924 3606432820297164789 11077970471070286076 7309899932411166431 9034079197912863392 4118312096793523583 13589442372592589911 1116141778717144530 7025167283302425579 529340586377412104 3666954115300957348 11156875313909892213 10291338951849362684 1992573938165491399 16974849921369212451 11002219890454256087 4156556611221635436 5744674996466603691 8927037483611622176 10872124251259737746 16265886131117714967 769151031142780636 9256622593833771761 2338900063651401660 9942438015021270779 14268342920963758437 17994478451235754730 15979226093959982143 9910126133432936466 17924224107369320795 15058742149155430808 14457445250453451922 14623762374966528334 13642237682549125275 1291231106678345995 11122275960958707893 10570954477067625164 8541765098913142688 15711462082560766968 14701800767258992940 9894715084964527425 16285534076737575725 18338411396375707583 13797825318708338583 15610864481465307639 17568319353317888882 3068738024773929799 10359239779605900904 9308535690224235788 11468667247874878085 18294607226150708146 4188578155935921534 3665447843037153531 17791276351689422866 848221925488530318 1678678484552080208 7804076326887903170 2841916578040677308 15088411549573785016 10055643327294309153 17025511805100568361 17893893886230440649 11905858632774387507 17033903867488563032 9186014759182953988 12016632851385750938 17776041953641997331 15363667554815425637 2554230740790527339 13554165005495445823 7494507069992754414 4193100950671762345 15720822201900947344 17807793275323962814 9772867205951454643 14126597781316612575 12350692758976374055 1390599153130018984 522398437413105479 1800169943530912721 16296515378703624841 7613245625066442365 10000389452774434724 5834734415372797679 2722170753342792295 4600653392429832391 14241575764730094124 15747852118597739155 15342120853766411631 4489669548918814107 9367877493796154762 4025421124129389608 8372386109339885406 2508668598641991684 2768629229739135183 3145370926991721216 18055746215097106264 1063621301448413495 15641550356071601866 6186595867951353025 12177955925642157061 8939276637082166334 9528820773012804197 4312297554295411252 16334485126188388036 17668785829858526347 1562695651951624611 11779082046357798835 13714243520224891614 9703589771841670549 10044252617159907318 17902329901369729393 14069467429369339759 15212418260204830898 10317892023770349857 9000718677319017683 14824689270456894445 4091976700002751361 9125118012867731970 3529962113132705700 1844198635046160647 11624340377453551031 16062904804544627285 13181507623952427240 8131678790333797744 331635860571725780 11565364559766974589 6775899951047847251 7900676131876562541 13346613243374822107 7724338641112821046 10532836544324236503 4339928643116227398 2324082785058007573 75167361997301747 13947940505113736843 2619578306410895389 2163973502616380092 13152753736566833343 5586827757195892965 9555268377243140780 6347629462060655877 7650631329687535154 4300858233681031620 6171220825625889938 16803039446978609843 14911524725972600359 11556304674803009179 1322313550413901923 4760269907853574782 3810122025652559971 7815262523820203312 8996172901002062224 4405456140467594770 4304771681345648742 4781894140647996785 2484429114252618686 5010354884388092665 11148702251719612085 12944303024759842433 619843192569341290 13727173856049152306 12903725269958124460 11031306302116557011 1620452666084350702 17569798798330775562 9392707595336106068 3253780947281578754 9115855505124365797 18
next_genome_id: 10000
next_species_id: 24
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19]]
  splits: [[1, 6, 10], [2, 6, 9], [3, 6, 7], [4, 5, 8], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3207751575115827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.366191509188419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5687608154219965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2993621007513325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11210362670160331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6132141738111234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03502214332251197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3162317726242869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6685710144053795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1031423084323357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18912872706293382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16630071232549265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8335357766277935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.517767629825419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.056370113507285824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7835926114977629, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11591719917170068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1765029667184232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23362675963536267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.856421459816552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3955184499211793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9779825669240005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8996524877314431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3945003676451697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.009011224466468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.22541226776819, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.206149130545835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3769656444972287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0082608062993077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3729448339010977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7766570975375586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.041790882935074325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.722589234419182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.009011224466468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.22541226776819, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.46412673577537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.572574973472102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4692781801934025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.949619302626738, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8800021580110793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.199303701829424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6823521830894205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2807552505911728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.924927251491325, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1262837824832178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2745627054578115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.204088196127735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32219918409901815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5149818791201992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.478978843892965, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5890132087814381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.250044070190473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2908532784673646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.823990730968511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.765453647033643, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16630071232549265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8335357766277935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.028851676673943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.646490815677236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.932590809103773, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7005647390149635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3945003676451697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.009011224466468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.22541226776819, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6284055907761597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2115935513410223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32276386705563453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10423752345735005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8563426813615036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7922976246169107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5651561866410374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.721518422140135, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.942866800805092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.070452689855283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2879059417100343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.04393162155177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.560815987420694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629833374427544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1255550948352473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4329988788920958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.9123248237232655, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4647408354093405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11019499077437006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25863529208023417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6823521830894205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0187654396479946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.235080110824191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.942866800805092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9855810818904431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4078333666031986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.04393162155177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8378149885691486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629833374427544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36847887666962564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4329988788920958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17415112813805844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.9123248237232655, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0045939898656586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.629609728242118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8740073956137504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1165993413044996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7664208652495907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5918097787069878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.690261220918607, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.724891839012089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768907853654372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.007353653799676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17828590446391557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.741085182769801, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4971768813646129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.500048277126938, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09632865881081004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.899492076980964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4692781801934025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9398180998818659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4852385780635806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.942866800805092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1115360070956726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6750181744816135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11589472896943803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.138743644966445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.15842399940517, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8386977082042155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2993621007513325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16758162590489434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0056234532854201325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0073975921168623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11019499077437006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3162317726242869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16630071232549265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.256565814003606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.325189060820965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.295193282560771, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2135506108780523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5332816688456058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.035217646471025876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16336305893827371, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.899492076980964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1344257688339727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629833374427544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8130609724307853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4329988788920958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.9123248237232655, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7879053564299006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.731480426338383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5332816688456058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2450739647167368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2734427531130815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.741085182769801, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5200048828690949, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.741521768193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.534651362015551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6534023233346131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5570758981451824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1203312868431752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.741085182769801, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.866957839284008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16630071232549265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6836025748444046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19662684953940712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7068492810976401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4414535612510168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.914353932757523, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.841944883250346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.181915620854237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4468879486613119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9849840660036036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.377186179453711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6836025748444046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3277421302689034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8938576579128079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681546003517569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5147304926519841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.226823627838687, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6533502193291525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5148581041764477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8335357766277935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7360285263594994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8609035167645746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6186565228039176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0968177412020097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.411677774363428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15902214546786012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.400821638914576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9066833205671141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.942866800805092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6104244731447013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9165000999134794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8378149885691486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629833374427544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7060177773516352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4329988788920958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.9123248237232655, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24891534345844385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6265329756234093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7879053564299006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.786057665592293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.741521768193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.633071577968451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04678793825838945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41856136264935984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.765453647033643, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2310566811417387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.116508338959583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49277486451499497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9024035971933927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.719454025528158, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8871054535856739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8836068964020509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.778546069603752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.079534702858724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5058459025392078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.060567453672374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2619007030322349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140370799508404, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.242862200993812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1310199575195239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5687608154219965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2993621007513325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.358927369119165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8853039555240145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6132141738111234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6417520308997672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3162317726242869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9869695087251655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23220301033678692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3940460792690772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.93974893426095, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7029629981712417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37115641872484717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6390168714942432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3277421302689034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9709329426680977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5265238037942699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.210185669914212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5808454667158267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.035235907358231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.949619302626738, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.595168163215243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3956537540263017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.04393162155177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8378149885691486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09877937854792246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681546003517569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6922718044680882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.6994115822292075, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.644414379049426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5075271195085155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4928980875228919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5579456928240841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8563076406949462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3696472374343204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.741521768193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7868651899281776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5570758981451824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.222301459631976, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9883676017789909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22564339602698416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.924216869691095, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47206340159933674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.899492076980964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.775523269914551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2181971701737102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3769656444972287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261482124380577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26030505187780073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329164842622044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5149755501637467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0662458095452878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0056234532854201325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6132141738111234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16304217751318906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.942866800805092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4711267603611887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1115360070956726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.04393162155177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8378149885691486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629833374427544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2970278087724614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4329988788920958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.626839348780544, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5849033010223788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5057834489098926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.178907247298168, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.864309245392512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.741521768193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5332816688456058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9398180998818659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.741085182769801, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7879053564299006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.741521768193997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768907853654372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5558452273243236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.741085182769801, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5644283886590691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1069760801546025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3701912778270655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.007246982934359103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.596390037039637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393862468809627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1993680266048231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.469573603216058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.835592440786757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4692781801934025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17710309134070262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4279551104540824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18705977947894376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1998088857348512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31155145104855486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8872526206908735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.39236195927759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5502257683094391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6316871148995019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.286199263068302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3909834204887457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12724093159592786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0956628921026603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07324750371530286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5808454667158267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4940026552953123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032193450559218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424110278498102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681546003517569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3493526790943395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8455361762806026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5644283886590691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.250044070190473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3769656444972287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.25233738831041, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.208836584813846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.04393162155177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8378149885691486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629833374427544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.33029293141741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.238006003768968, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.206149130545835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2612882985688576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.181773879108621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6186259098324006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.741085182769801, enabled: true}
      - {innovation: 14, source: 2, target: 9, weight: 1, enabled: true}
      - {innovation: 15, source: 9, target: 6, weight: 0.5139325449287757, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.073505205459741, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2462752810607283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8645863278636556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2706737187107108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.741085182769801, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3729448339010977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1115360070956726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.04393162155177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8378149885691486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7477313683841451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4329988788920958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6145182112766763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.9123248237232655, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3729448339010977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3905892345425133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0042398696183223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19664281829935082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.627782030542776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3162317726242869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.22541226776819, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2459071189631357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095648056976619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8834200975639023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2618865904983405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.50554803740666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7277891241335928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.134591672076995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4165396476724441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5570758981451824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.790291169121544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.382914143062956, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24018025345656868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.390352239667967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768907853654372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394964312950957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0067036127196733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8442294608475329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5582691080906661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6836025748444046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9863987151660745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08353555459463974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.321808226768504, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8481971052533976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.51140275077188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6836025748444046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.04393162155177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5629833374427544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3762258559724825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4329988788920958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5110177059475367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17882564737998385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10898536051371846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7350734511017321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2092319970280481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.944110132006037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1993680266048231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417427828305501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3277421302689034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.683549266303217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34258201275180905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5570758981451824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18705977947894376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.1016578892006095, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3239352831836777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.207994677283152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.368808489060878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0236485511565134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7477313683841451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12842132322665467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11836736797744246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1993680266048231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2062202098060726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4692781801934025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9911418029736494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9398180998818659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18705977947894376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.949619302626738, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4410549345547483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.313985764358629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3277421302689034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.775523269914551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9398180998818659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5277351598112194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4477066484826253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.923558505610417, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4058479472232412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16630071232549265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.932590809103773, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3239352831836777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6836025748444046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.284824835381184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08945769244723567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5279217299421511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2682814651823662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797227480645062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37115641872484717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.492138514496971, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4078985841332576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14371939362485808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6093200966835951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5808454667158267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18705977947894376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.343000787773995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16630071232549265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8335357766277935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1965455565400034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06084513057876345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.932590809103773, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01753143852611236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0468312212538518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.414377908246459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7664208652495907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04604165669778679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.140955530635753, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7489476885791175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2998465635960459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3761557753398814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7290122428973325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.645388007725709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.528358354019842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02936479145657872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1502783637400514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6950804769615533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8386475700583065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3993587089354818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3714258874786363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.821111360783858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768907853654372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23038836772656776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0785525249137444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433652696073119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03824268334786313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6601099966584525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7290122428973325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.302058922326237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5265238037942699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0730257635154388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5808454667158267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18705977947894376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.169450542985039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0411304452080445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.250044070190473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7733448487648642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.783933943730208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7311579821043828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7464627567719078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6742388683830873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8185884318752796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3756508408247281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681546003517569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5487505193597053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2104934607223386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2640509435563345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3239352831836777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6966053217211745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5928890436693464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.994142520273349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3870625802506228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8457737976333979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37115641872484717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6601099966584525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7290122428973325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.041356726496932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1672102571076106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3626198543169175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5052186741086806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.351561027357693, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4822067338168501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8335357766277935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9799108694681578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4534480632859288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8295968515562722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1211176772452978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6995405999912088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44078769106602445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6836025748444046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.642678749354179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0912744192451096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0056234532854201325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6132141738111234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3162317726242869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.458418048418027, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37115641872484717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9741247930356491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7290122428973325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9312298247473003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5265238037942699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16063718535391858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5808454667158267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5052186741086806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.896068985191646, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.856421459816552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4822067338168501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3303758094107145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7290122428973325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.625641093044304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3756508408247281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9526361934483281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09649184820590778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.932590809103773, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215387483381237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3729448339010977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8261299784734295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.250044070190473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9746019649534396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09960716802316955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0540698766915675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.852830370224834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.009011224466468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.22541226776819, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23100870455855183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.736148777095578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8290648801151224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1014977701704565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22079163054688888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5139325449287757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 24
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9866
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8119358003866508, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.018685454404877667, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.241372198539716, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8805324473473657, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.9860954975799836, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5918751561244932, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6941945468057656, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.21185102351280205, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.70130623807118, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -6.146568747638267, enabled: true}
champion:
  fitness: 10
  generation: 24
  genome:
    id: 2432
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425926834063384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0859543312101287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1264058104196497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7612261543638472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45824250299499764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8066181085098523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1513909699824536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49284960038827785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.178888812015898, enabled: true}
history:
  - [0, 0.028471848773249226, 0.00028471849240634, 0.002832913183588508, 0, 8, 1, 6, 10, 0]
  - [1, 8.39102394323905, 0.08419495792012394, 0.8348725313978546, 0, 158, 1, 6, 10, 0]
  - [2, 8.39102394323905, 0.11119950717203084, 0.8752410456785837, 0, 200, 1, 6, 10, 0]
  - [3, 8.39102394323905, 0.09066322792173706, 0.8357322762319753, 0, 300, 1, 6, 10, 0]
  - [4, 8.39102394323905, 0.0839112901376151, 0.8348962352618626, 0, 400, 1, 6, 10, 0]
  - [5, 8.39102394323905, 0.09582450631137476, 0.8405366403593811, 0, 500, 1, 6, 10, 0]
  - [6, 8.39102394323905, 0.09230703435947736, 0.8381966611509171, 0, 600, 1, 6, 10, 0]
  - [7, 8.39102394323905, 0.12234353140465021, 0.8682934977423823, 0, 700, 1, 6, 10, 0]
  - [8, 8.39102394323905, 0.2259651338390288, 1.2044695623675115, 0, 800, 1, 6, 10, 0]
  - [9, 9.015105068201379, 0.2955992079618956, 1.3576360259306408, 0, 966, 1, 6, 10.01, 0.01]
  - [10, 9.015105068201379, 0.12826922922295256, 0.9661517920059466, 0, 1000, 2, 6, 10, 0]
  - [11, 9.015105068201379, 0.219515960444777, 1.162785934969361, 0, 1100, 1, 6, 10, 0]
  - [12, 9.015105068201379, 0.19277609795894105, 1.0917354474815903, 0, 1200, 1, 6, 10, 0]
  - [13, 9.015105068201379, 0.1980164798648962, 1.1159056812299932, 0, 1300, 1, 6, 10, 0]
  - [14, 9.015105068201379, 0.2544702545896722, 1.2076631841121594, 0, 1400, 1, 6, 10, 0]
  - [15, 9.015105068201379, 0.18118505778485225, 1.0161015622150416, 0, 1500, 1, 6, 10, 0]
  - [16, 9.015105068201379, 0.20636166808762518, 1.0073213544188016, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 9.015105068201379, 0.33044018338500486, 1.194206962578189, 0, 1700, 1, 6, 10, 0]
  - [18, 9.015105068201379, 0.44966242060595596, 1.2881410847863974, 0, 1800, 2, 6, 10, 0]
  - [19, 9.015105068201379, 0.4038076839793822, 1.4553283954428728, 0, 1900, 1, 6, 10, 0]
  - [20, 9.015105068201379, 0.4668837437219227, 1.5119761916111747, 0, 2000, 2, 6, 10, 0]
  - [21, 9.015105068201379, 0.6278394547427626, 1.6410437916802412, 0, 2100, 1, 6, 10, 0]
  - [22, 9.015105068201379, 0.606035120931704, 1.7026464565154793, 0, 2200, 2, 6, 10, 0]
  - [23, 9.015105068201379, 0.8911480408531973, 1.8961832639995928, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 1.0297861784063265, 2.256727687455944, 0, 2432, 2, 6, 10, 0]
  - [25, 10, 1.075677723164533, 2.3072257992049963, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 1.6049901434154747, 2.565021085298388, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 1.2327349728625676, 2.162297803024729, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 1.6428242523006247, 2.4772817359017587, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 1.4903071915170265, 2.40067175601024, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.6388013463680338, 2.7168487179657888, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.0049191104858044, 2.021591777465661, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 1.6149170834401263, 2.390897602009318, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.4012552187931009, 2.4738850126614365, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 2.119547436915211, 2.8230851123510794, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 1.7044070468407697, 2.7351588847335013, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 1.6598081560417168, 2.7757047843501965, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 1.4949960710307868, 2.522394250930474, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 1.3600293640951042, 2.2423406808235993, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 1.6136474168010069, 2.38080235329471, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.3682046775437038, 2.550096269210072, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 2.3872381394205617, 3.0393981822585707, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.7043202005089455, 2.868046913455585, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 1.9276868869676347, 2.7600355014560303, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.6453423832715282, 2.7988215907448697, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.198690054823601, 3.1111909048141793, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.3351287229979625, 2.976623439309954, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.9477353422926824, 2.8318191237154107, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.105336050891375, 3.070372236082108, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.6996420794161802, 2.537896716644537, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 1.7910157999682812, 2.8917618947806654, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.7602882541009361, 2.6081830113544604, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 1.9970202972826012, 2.7947643987974744, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 2.010259819512691, 2.665288106240416, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.038078964257749, 2.8639795954133165, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 1.8262615461622227, 2.660223451718179, 0, 5500, 2, 6, 10, 0]
  - [56, 10, 1.6259983222028622, 2.437846595880151, 0, 5600, 1, 6, 10.01, 0.01]
  - [57, 10, 2.0437413141175846, 2.686542907420916, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 2.259501046442416, 2.92863413588267, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.252982006930485, 3.000348863079239, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 2.5254087514602097, 3.239497026039127, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 2.6668567853495575, 3.206627490316425, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 2.1477911556705385, 2.96242360541886, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 2.0978497039596022, 2.9388497222833623, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 2.4991978942215978, 3.03763258895575, 0, 6400, 3, 6, 10, 0]
  - [65, 10, 2.900061827141128, 3.1598416490829564, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 3.000726505478539, 3.114246268950805, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 3.095918383810109, 3.2570277801767387, 0, 6700, 1, 6, 10.01, 0.01]
  - [68, 10, 2.079259881985859, 2.9126249948404634, 0, 6800, 1, 6, 10.04, 0.05]
  - [69, 10, 2.105720635236133, 3.131624707130943, 0, 6900, 1, 6, 9.95, 0.01]
  - [70, 10, 2.103752272052535, 2.9373722213183036, 0, 7000, 1, 6, 9.96, 0.05]
  - [71, 10, 2.8269075287375545, 3.250760752291863, 0, 7100, 1, 6, 9.83, 0.02]
  - [72, 10, 1.7366540212247625, 2.630681229426779, 0, 7200, 1, 6, 9.68, 0]
  - [73, 10, 2.1612643639971414, 2.954492789832502, 0, 7300, 1, 6, 9.57, 0]
  - [74, 10, 2.7003299349950756, 3.1551075828938786, 0, 7400, 2, 6, 9.62, 0]
  - [75, 10, 2.1119157462104625, 3.0602442422532943, 0, 7500, 2, 6, 9.8, 0]
  - [76, 10, 1.161948196910659, 2.127735010875437, 0, 7600, 2, 6, 9.55, 0]
  - [77, 10, 1.0030745875639147, 2.1125473944804325, 0, 7700, 2, 6, 9.82, 0]
  - [78, 10, 2.068214878687462, 2.893331308805724, 0, 7800, 2, 6, 9.84, 0]
  - [79, 10, 2.611476663032935, 3.127483690530707, 0, 7900, 1, 6, 9.9, 0]
  - [80, 10, 2.252181292860061, 3.0309148861619293, 0, 8000, 2, 6, 9.94, 0]
  - [81, 10, 2.395288721274541, 3.2095650674227993, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 2.107311521318434, 3.1874522666394363, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 2.4339877290392127, 3.2607195752244795, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.197273048777719, 2.9462343559628503, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 2.6225542848132233, 3.2528471588976497, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 3.011257559456406, 3.5929542943910144, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 2.8350588746096292, 3.5328509884167656, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 2.620049752398377, 3.4689706942376524, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 3.0694840620618407, 3.548415086361115, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 2.530785333677516, 3.2859629037494984, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 2.455394334466017, 3.193441965078655, 0, 9100, 1, 6, 10.01, 0.01]
  - [92, 10, 2.3918885983289098, 3.188313055007524, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.7522115493634596, 3.550327493077509, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.24816296550823, 3.0670593663554344, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 2.462773105527301, 3.1838210782249723, 0, 9500, 1, 6, 10.01, 0.01]
  - [96, 10, 3.0340674174814315, 3.5179247935353093, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 2.4625338991233003, 3.3867903473132266, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 2.89483204889641, 3.4433640682028077, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 9164546985e5b825
