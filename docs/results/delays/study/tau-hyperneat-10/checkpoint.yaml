taugait_checkpoint: 1
generation: 28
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

rng: 18244072401013019616 14731362967239904077 13769359137115316949 6474680776244039308 8346578757781313272 569613413134216230 15162859815517410137 1299719126720407024 14108813771128210800 10007896278485233549 1616825186878338155 9537985807538851257 11643976934561746282 12688489732869925585 6250466424777025545 7048536051868227226 8143617191074654439 15425866553957148984 15983240905884486204 3039305280669197577 13837815901257681246 5155168999406921268 1103636771996931975 14252739957275510163 8577849036093681388 14055963915764882568 11154800647351653711 10557811400576174924 5324829131904573732 6757587578876003555 15668777888765584483 12900127982928621502 18303790720519321318 9399998754464485224 501409123415372049 13517318551947728250 8620773310925245308 14636135579380380531 14777939342760676689 8083214074607696926 4626069836212546248 13793166046816838696 16718581708278588937 1118294299037422498 17140922261556977845 15462891628995840385 14026076672687521147 3082636570182142404 11513354206453793011 853556700565476704 11559542108277477422 17864950740999926426 7584206683017574016 15328099153818592115 17379556300282157594 2264992678634448184 11637360580685180063 962212795075645115 2271166179829940625 10299492555774643827 11899727295209501368 18386725710900642830 1290767080806751866 3581833352201864515 127042625525371441 16429212300070975626 920110275739361991 2763578279350289449 5953184104915233148 7887422801121727985 9486088219619733575 12793023348690172885 9364140716423799839 5628975983726966182 1322005288071928854 5415547472263461735 2788106362179031297 1640752475781328063 12221739729031175353 16529337972355036445 6375361895436679468 17700380650035341991 8134761477192776191 435782555257602195 17481244459837319618 9203213409202971341 9529479317557383015 4972843092833330207 6987360034099016363 12917454662234969801 6659971060242599493 7202349579031750221 10908744231176224554 16595233547684532328 7951905630849479687 4725803056926534822 6396458297952362211 941942597280994911 14446277964564566618 16758859582719607670 6482757125802598808 6701635215704243900 1762020717364331750 4555535620304591039 861157067313778544 5961403339122327246 617612004236412781 17393542322975825260 15665649078173365387 14700327734836260502 6810921159646089221 6910812490996942812 8999386046079497865 9620660976992182321 13779952899374439552 7363359968137708808 14988794846391743778 9001908325608527184 6698433861584520415 14859449063726294644 16663489776064247165 16908991516805627293 15047446977281531778 11146394288282905696 16140685028174519246 8287030434305852861 13643621766039667008 5831521011908923163 13971249422658618384 8771243148100562341 4913308952455452825 14646312199167223609 11617524432786095038 16180206997203197486 581872563997838987 7109676049811220895 13515313239382882990 13102002932945054719 17176422151500472241 13028597784172277598 9904927330684590816 13823837020129281243 2719645768459910315 15554902559892735068 12257815560926566410 15848885637536538117 12977519914887114132 14859060766075679038 4308155984385438957 6836896533314284692 2001970698733629316 7554226090952150804 7260997795417585666 4217266801038016219 8453572222094219503 5262580540775313513 365371920623921381 15937021506556095679 15412382872197554402 17183881688270417749 18205218239749571215 2791112318143140968 1822400042728626716 333457631437668108 6470015976981979776 17457896988288885903 16517442274020095860 16805601060097744841 15513871423815117272 14461608608070802145 8987418364622240343 8596852265464031341 765680503569950516 14391324801782101469 11436269623215426711 775493957929410694 15765272606894704569 11805201915949072457 6639530323450596818 8069818030322442536 8549708448765607881 17181663047819908725 3198994857103563684 6119546791594950424 17842549032096773518 12296089013375874955 8991684569889262202 11378575859564507088 242728663283595869 6600585243951022551 1964694632343101540 11158010717879229230 8318215720711940224 15865873636411242930 10176823881861349941 2587233852621793767 2528816704393847578 18068709832003567048 3399154197778377103 11919778185327545000 11756990906165408731 18446389282026255843 14989380069033108577 4788307863913701781 10319248520381817519 3925659358576474585 6302617512355302703 3380640597392899842 15932029650609508721 1490282551343787511 13904963900525740455 6809476780395697213 10398754976327695068 4148146889749117243 8243247310514021682 5608561685883937802 8030792424015049379 15389267347174872035 10614940253684583577 13025905481549142101 10396223865115472370 3510767448556623224 14901320243447212600 6625863618666320972 1806611555286736983 12715252987267851494 15632833514722235911 11372286326323222038 5995442560476938777 9573918938851290495 14024240760137196359 7401135930366952378 9931965408189438663 2358096354025132522 15909540042505206774 16590340377369748044 13262636922620807673 15341256896771248361 18043461998641263944 13545173831734250583 684972768729415388 11321159230266743534 5530071650525222020 10183760237179232578 3146746427396235074 3040779926782283908 6890623174560912554 5757885661026643923 16143391163222872120 8989437855037651403 8722747222993368436 10864623515577999730 10959000460931823186 14207753939465246700 15593534119315318844 4057206169253072880 17047903718379419411 1343552645166661341 10915459853963371434 5335837428962459846 9232984306977253413 18307336751581274460 350377389908866537 1020037373024227044 7245882907816421531 16427335362053880274 2434192750600792593 10385878265882457123 17720774325999538171 6325528445188098557 9540122030745135138 11974636455800215798 10384543073240142202 13554758624628514117 17259382794369368139 3710938036778474011 7267138934551550550 16095972951418780960 3056979942848235818 17032303514926586611 4599269953525278014 8276256959540598822 15250921606975194475 6019637732266791236 6196948340370066064 10344507388890416741 5997091924925980890 9025336532216248193 220063816323884333 4396475240525916956 9038452273447711262 8949288789586327425 15873113329390772862 6980524284818268341 13891648879262186700 12596691435696174360 9290651870031432427 17377819652938429555 5069693295733769097 13496268833313373500 17737143020217649932 6802930539604490776 524880956464204815 18143190683446348142 17662119830527374456 12615538529677724660 15330450825189462784 958767914478225677 13650560937672337701 2238564998342864209 15434952732253188644 1094562053403343257 79
next_genome_id: 2900
next_species_id: 54
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 6, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[0, 6, 9], [2, 7, 10], [4, 7, 11]]
genomes:
  - id: 2800
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2365372151703573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3256194185681056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.008976073674134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.105574477439671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9877110059279544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1250193288332319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2801
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6380775041060933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2750254906416085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8836630906638305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2954943658509959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0045960927706763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9086541221783813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49288545600482725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9703010563731043, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5890370595212715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2802
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.015240343491954939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07573693110488633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.409854526595979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3629382210227918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1230885551768974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902447919002554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1209153054789633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.175243756193563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14462836787731792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4968322993430765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44778033578319654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0613957390782669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7177092709365887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2803
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4333631226635863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9142016235300012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6373974164250522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1230885551768974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902447919002554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48254983041600086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1188502690478823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.060192041585519, enabled: true}
  - id: 2804
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7359168981576372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2365372151703573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3256194185681056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1690189351740103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9911057879459926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902447919002554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2162188750410283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2393518553074382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6635257519162756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4231088909367996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.589474614066811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1250193288332319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1341750646359463, enabled: true}
  - id: 2805
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4768948095119451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.514461577974437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7319499542210004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4424496349869713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3287474019710691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7912054450494415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8847636048194081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2012089837577105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5873347570171075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2034406717230772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09817602531455005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13290628909828428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2908858331422341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1275727951044736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.298537485785265, enabled: true}
  - id: 2806
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011044477333692848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1518236086378971, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5701670426291205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.008976073674134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9877110059279544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0766227358986145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21890308506309075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2807
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07680120128367346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8002626142953582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5381442996349386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3381992863834484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8428808564616084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9599258691143974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9660326687223648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13290628909828428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27899296263643225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.13698102139058, enabled: true}
  - id: 2808
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.998583440094335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0816948446541995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.825714355881729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4012899116133448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7120218948645682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.027965006404928383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.052231210176049, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4763411044718043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007947992596782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6903919502240919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31477518480867767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.186769886691909, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9203662108864084, enabled: true}
  - id: 2809
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.739897513984123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0925284581482753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13066430685657893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8002626142953582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5381442996349386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08266343903126905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.018667092236970176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8428808564616084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4947715967350797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22061881623661017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2584775153455585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6999395495334613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.145012658433225, enabled: true}
  - id: 2810
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7359168981576372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8045498905486963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9142016235300012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.778670098989393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04935041381549876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902447919002554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.174652468082559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5369943666682424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.175243756193563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9718165534990908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44778033578319654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2283808329380546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1188502690478823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2811
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4668634253365145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02684047957839586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1443031024806696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7223974033880028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9423474819813699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.308748159318231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9086541221783813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5211791966608535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.869547079608894, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3259711260327077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0262734732354692, enabled: true}
  - id: 2812
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.221711259613513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22661195949863355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5921129027264449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3094759014043187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26130339797604507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3367674665352022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2813
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3001578456200793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1418529950516119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5598278424492544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3683207735163583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9228997983581109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1712608297319242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6983861896872524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9599258691143974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34028887272714803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5609034018604605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2908858331422341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4268527018607653, enabled: true}
  - id: 2814
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.604473203402954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20689575071330962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4465278819698844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11895905712316635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42619989928592183, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46563491854935013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7759583997131598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3064011587206878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0403117069965515, enabled: true}
  - id: 2815
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36902855307743043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5701670426291205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5630455175562408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08806554296428715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007947992596782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6903919502240919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3259711260327077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2816
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0806087978073629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2750254906416085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8836630906638305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9423474819813699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0690289863699087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9086541221783813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3143518991682233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24014953224427066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2817
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0265734466030323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.176385009143384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31447841528733134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3256194185681056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6858533794351049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.105574477439671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1465454295118913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4043229226784214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2818
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.657882334753208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.80836177958134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16823372428301855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48254983041600086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10912831433062864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3259711260327077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2819
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7359168981576372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15750281641636238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9142016235300012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6493969654694101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7177214199404375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1230885551768974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8594332396128892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7166948862431561, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.175243756193563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1188502690478823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2583257947683704, enabled: true}
  - id: 2820
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9300042731277864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6294102750176098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07570064412896266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7299589135280944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16823372428301855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.329859664540942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48254983041600086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3703474198254622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8495445587884052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9659087390741771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4757332639126012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3259711260327077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2821
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6181544228884484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8974439349630674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.876634876008565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7201207287329012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4699388563000086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007947992596782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6903919502240919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2822
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5408198904725878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01648878019755745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7775185485205722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.008976073674134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8428808564616084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18641697828877557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2908858331422341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1250193288332319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2823
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.008648133696353727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4012899116133448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6866380820861044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09491610278083404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3287474019710691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7912054450494415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5543927206960655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.425153105916878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.549620842568036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5921676839899666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09817602531455005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43400634385284675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3534722530399694, enabled: true}
  - id: 2824
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0925284581482753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0733010796440478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7612051515820675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5381442996349386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1712608297319242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7963897502893698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34147333164160487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8428808564616084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8257061399069353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13290628909828428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2785563376398459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0367187738463324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508263001058871, enabled: true}
  - id: 2825
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.604473203402954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35681139010825313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6866380820861044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4739233706077485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19692132773582535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.056192868557784714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.425153105916878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.948063888534176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9102904170168187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013088049853559443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6545413319136899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0159825858593607, enabled: true}
  - id: 2826
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7359168981576372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5701670426291205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9437108799860028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028789270516811377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3664524237625033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5537206484396234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8356318531782971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27103902406751723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2631129151286287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44778033578319654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21890308506309075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6255729232518452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6744372092253201, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.834525429530805, enabled: true}
  - id: 2827
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8002626142953582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.160034936611023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8974439349630674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9206887054870952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2052974524359854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8428808564616084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18641697828877557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13290628909828428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2908858331422341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0367187738463324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3112335019280206, enabled: true}
  - id: 2828
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.767049384417178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0816948446541995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4012899116133448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7766107145109263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3287474019710691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7912054450494415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2402536275033637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8913207871586304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6257143041531873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4252903840407305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09817602531455005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.028865974917176684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281343106014613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.298537485785265, enabled: true}
  - id: 2829
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0925284581482753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8002626142953582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5381442996349386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1712608297319242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.981694046547801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41574619184946837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7655431754604318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18641697828877557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13290628909828428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2908858331422341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3869018343648523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0941586018175857, enabled: true}
  - id: 2830
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18240237998919662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8235821320513382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016391484621555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.799162422011439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0544969919252145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9877110059279544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1412322714823928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1367737389141087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5637782082631537, enabled: true}
  - id: 2831
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.604473203402954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5328966159044182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5598278424492544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4097742668505057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9228997983581109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4739233706077485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11515250007848771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.948063888534176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9102904170168187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.979300936484975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2832
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3685343732083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1826018192130854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4593033364540873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0917424533067265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4450115159391128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49868414659093285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8392161268313286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3259711260327077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2833
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36902855307743043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9791623606315185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6563896397327458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.407720657931496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.377108859314362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.054309500325315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0097079640064228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6561993713499539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8734511207282123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007947992596782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6903919502240919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2834
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0527664602828195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8747516318723587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9035377462999572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1335610826305222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6303501069203689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1600295694272758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25171604302592643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05624609574245834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9524753366871795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14737600284698404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1094343851641801, enabled: true}
  - id: 2835
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4199856407690603, enabled: true}
  - id: 2836
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8208816139008488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1265531277829302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10041275505868497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.046291993321699226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6431915946320531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5484840819574586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4199856407690603, enabled: true}
  - id: 2837
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0406169743273774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6816181620488366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2775684302007949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.225680575956873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2838
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2195997909795577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38449233732687604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.092627034282528, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.124557307831345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48677661295211594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.173139532839544, enabled: true}
  - id: 2839
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1774336873707907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256300127928725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.578501542136528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4199856407690603, enabled: true}
  - id: 2840
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7079627299132929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2260346049303186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7444346902843066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40417015774164566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2841
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867315346834658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.453677446236256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.819025153413666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46856876964697713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1228800153982594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1684410393614373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5410904294577323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7603991394767107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6140871858991712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2345825567449387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2842
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7160372354251976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0632067494415978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1371834345551382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7052962000088533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8706762389739249, enabled: true}
  - id: 2843
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2345639786320355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2758456538101971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36719936183842194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3009870432396396, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32331051420118007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2780047691658143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2844
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2824512630171456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8384726110683944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0572339125238965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3793100821295776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6140871858991712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0581875357850659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2845
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03193842347951459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.432983342237902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416996494705514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6063002354055845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.085543611761166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9610668695024143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3368090363367644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5748107885734948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0069100890477462595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3923326651304379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2846
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6538988324957526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4475253954262843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09734307892040484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008777603065275086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2847
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6774250018384802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.183937913012061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9033485965731414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15056130919491295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867088252094536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7104684273982825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.910174893462835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7066524156828646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3257132958069474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1486800830546981, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547935692635557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7277130167010938, enabled: true}
  - id: 2848
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6511448065586982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7476079099933854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.151485861569852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3199813254766274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6140871858991712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2849
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.432983342237902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.514773699504024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.394667827553379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47866372831896375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4712713491453406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02096536003516103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3991074323440713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7395208289329432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.770953223348964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6537727082760523, enabled: true}
  - id: 2850
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.836447696649229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.89504646224988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2205164607982635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8671828755703289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9171236908340668, enabled: true}
  - id: 2851
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4174962226204388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24305458164103216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08133706491665371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5311739745634736, enabled: true}
  - id: 2852
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1252642496220235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24462699700926704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.559127563815818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1109934215391081, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9757090187698549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3266446601760706, enabled: true}
  - id: 2853
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6675855893381186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9630375134291537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.221873725541562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7104684273982825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.725514358630605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3328139668897562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0576335870964577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6140871858991712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2854
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3207382207238083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.64541768918294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19151675633898807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7104684273982825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1449128614743653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06177403488684163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0564796098893385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2855
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8995852071945865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010455849848788556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2758456538101971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9758964188886066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4533273410946374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2856
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11151340482528471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16499008972842258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5430987988518288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7168393348732737, enabled: true}
  - id: 2857
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.371734565171657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.290876301922742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2758456538101971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5506261443794194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4034814821989112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16176004601680005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25614912674478874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2858
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38243692529851336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.706339512188579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4074252896722944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4236876950553974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8881343642093358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0957739272098186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.846310245500997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1023713290726185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2859
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.83335397787177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9603524670321293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4468736100933588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24408128099038295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9089212503780177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.002866465183000072, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1043036822186019, enabled: true}
  - id: 2860
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3080834028294714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2758456538101971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.733707967647825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05437285139533832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.006743285418172457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7799207830619312, enabled: true}
  - id: 2861
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.436899505163841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39188036561691475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2758456538101971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38662542656319554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1559685095955272, enabled: true}
  - id: 2862
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1189063069289914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10306647427546856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2758456538101971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.003604356950211468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6259460782041595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9550087440653114, enabled: true}
  - id: 2863
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.762839402703918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6621937271927981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6049171336553172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2396761305910054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5038649788148524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.342080728722884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1475670557841448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2864
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8387001632829392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19029225652629242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19998732765453076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5200011818585675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6161900817591824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4786336869942023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8624920094509864, enabled: true}
  - id: 2865
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8031674576305121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2499121283610743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.432983342237902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6211080756281226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7104684273982825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0370958916738533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0987394530865775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.350433979541972, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1352710396170217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2866
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.432983342237902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1818671702646004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7003041991238659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0870468235201145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1617468797174444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.854752832780096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24857354273981258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2867
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.432983342237902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15175136625453162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7167939025564585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1056797952390538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5474488156069035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3415640781828684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44177651442441346, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6607727579890896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6140871858991712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1521063108053364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15113724622022168, enabled: true}
  - id: 2868
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20330721816315128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46637169823276436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2100738078240085, enabled: true}
  - id: 2869
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20330721816315128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1302843579557273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05437984358522024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.451486845791342, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9135929636354866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04445653897175139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0844060886788611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.203033489384009, enabled: true}
  - id: 2870
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.105404076357835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20330721816315128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.326793139259638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46637169823276436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22654512387459794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6223425958589152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2100738078240085, enabled: true}
  - id: 2871
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5293036039091035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5931624392167674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2986913720854962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2872
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5293036039091035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5931624392167674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08252295163293494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1859581133411896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4965782661868405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.042102489971836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2986913720854962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.799652064634978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7191698550766723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.928060618542311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2873
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5293036039091035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5931624392167674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13838797767582595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2758821017378086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2066920130918475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2986913720854962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0825844590430536, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07000559277629603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5811648644925639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.764397919979928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1096737296368704, enabled: true}
  - id: 2874
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7620032125596121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7083505560803713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.040556614516355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.529215587730221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2875
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3384068116746803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5954573514814285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7468005751534683, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4259286278198781, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2336042941488183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21644216371099323, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2876
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18818503984983134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.149909490398234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6988589962157326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4175788329033594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0795737403480794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2877
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7149006713965007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3631676032150331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20781132960315207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6405022954104354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4588671650088574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5587970078641145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38594903523941315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1012618990436804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.09581147953015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5396820627367782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9423041545127726, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8312342688354579, enabled: true}
  - id: 2878
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37559155667979904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1659530612563932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6829256832498631, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4267791742403522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4428821252044792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2879
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7620032125596121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1596470069510203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14812661882917005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.18091933992008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.529215587730221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7949149701125265, enabled: true}
  - id: 2880
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16065337591381296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061092234826561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6069299075638955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5292871453496484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2930019064988495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.124641046690071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.040556614516355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.00026545033162894693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2881
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.402978802493814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1471173577884623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0558156852228608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.030685030207613456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0643687561055057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7346419205062427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1588365997319696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2882
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0858838577941308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6824615909865611, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1180838138245763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006699058014056236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6078770385974821, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5151805958113883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2883
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.473739239927926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9413445058237893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04409400925733353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1041429145468667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7083505560803713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7771044137564564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6967229877316725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.529215587730221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5277825142596857, enabled: true}
  - id: 2884
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3117249437974018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6732104779052537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0212282091729277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3882030511193089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6951925088186512, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10890504876700438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.512522864443987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.008449337879384115, enabled: true}
  - id: 2885
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5896050316708785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18825823673774295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.460111622272436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.761426123729984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3331895349774803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.117134359358537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44776303540494256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46060450698357047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.529215587730221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9591632825314154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2886
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1537106849053346, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33394959890520637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.933878123775473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3344610689471982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14538242540530955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2887
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5485833456061624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18800378664975992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1561964456962681, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6554677456078414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2888
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0370594792640255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7620032125596121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.019082658640607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34825774262535436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7083505560803713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34018206399775264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7055283584144394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19470772304249584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7571978068070888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.040556614516355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8097332433746821, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5191698587852908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2889
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22430541832034784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19002093216402888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.223455655396177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7382742828458733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.303642357413627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2890
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3852872418902495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7620032125596121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10744583502776456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7083505560803713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.232276144216269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4312816101690688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.865477656007525, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.040556614516355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8808698738095437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3150958608984187, enabled: true}
  - id: 2891
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.219077168573588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5039522811266552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.536224304920528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2864573853976851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5460526622774104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2813993465999587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30654832104643503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2892
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3566652923794464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6524101883294504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7008205768341655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2893
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21567205031480574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6095866416202324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11432848064702117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09491623306162397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9259146916053662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.040556614516355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2894
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5612120218869956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6533252459553709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.324793929983614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3992858720774534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0712848875118905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2343301084675402, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44823512753757666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2608341200902906, enabled: true}
  - id: 2895
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7083505560803713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8991015542114393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7051541854554642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9324442666205148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2896
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8435553004231577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20855437925086617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9830604798360234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9639219309772225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6436305311362798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16665608555065403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.529215587730221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.887636867256116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2897
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7222368954189953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6409453465813049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34859551305714365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24685560269991857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39314028516118216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2898
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3021376577092468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22736266988482623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.012533023152959788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2899
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7620032125596121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1905851689335149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7083505560803713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0159141451298095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.040556614516355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.529215587730221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 8
    created: 0
    members: [2800, 2805, 2806, 2807, 2808, 2812, 2815, 2817, 2818, 2825, 2828, 2830, 2831, 2832, 2868, 2869, 2870]
    representative:
      id: 2727
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.604473203402954, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0645389538899894, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.6809483011739177, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.38187705621727897, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19692132773582535, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.18000671399294743, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.593365803105668, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15282910920643786, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2395181379937652, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.31402988541550186, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.501095189001648, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2042376806695321, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.04860469481408791, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3240489118536223, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2858343106846157, enabled: true}
  - id: 25
    best_fitness: 10
    last_improved: 17
    created: 13
    members: [2835, 2836, 2837, 2838, 2839, 2840, 2841, 2842, 2843, 2844, 2845, 2846, 2848, 2849, 2850, 2851, 2852, 2853, 2855, 2856, 2857, 2858, 2859, 2860, 2861, 2862, 2863, 2864, 2866, 2867, 2874, 2876, 2879, 2880, 2881, 2882, 2883, 2886, 2887, 2888, 2891, 2892, 2894, 2895, 2896, 2898, 2899]
    representative:
      id: 2746
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0779097638013857, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4022097486348128, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.392889502388942, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.23737018615447047, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8570431682211128, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5353947208248984, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.49271614229529326, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0570242352049306, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.28551557411318035, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.1331433488785165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4015936665424087, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8128779518398112, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.075837330282575, enabled: true}
  - id: 46
    best_fitness: 0.9524105543712562
    last_improved: 27
    created: 25
    members: [2801, 2811, 2814, 2816, 2820, 2834, 2871, 2872, 2873]
    representative:
      id: 2795
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5293036039091035, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5931624392167674, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2986913720854962, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 48
    best_fitness: 0
    last_improved: 26
    created: 26
    members: [2802, 2803, 2809, 2813, 2819, 2821, 2822, 2824, 2826, 2827, 2829]
    representative:
      id: 2711
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4531180210839332, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6429779972398046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6134792823101458, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.9017893700554995, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4933381409955344, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5168873410358301, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4378106222871594, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5231582988185555, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7890272640174916, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.33044732092501516, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0202427964462886, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2026773464753785, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23358922381615121, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1455138321915377, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.1207243358022998, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.7096780802510527, enabled: true}
  - id: 49
    best_fitness: 1.8427095641792558e-25
    last_improved: 27
    created: 27
    members: [2804, 2823]
    representative:
      id: 2706
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6429779972398046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3665979751559694, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.123553311981757, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4933381409955344, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8159318130978512, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.28253884559331666, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9922158539263028, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9789222086868195, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5806516205252715, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4594625667389622, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.33044732092501516, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0202427964462886, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1487609159860009, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.36320241941620546, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.07811347271952679, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.3474698490367207, enabled: true}
  - id: 51
    best_fitness: 10
    last_improved: 27
    created: 27
    members: [2847, 2875, 2877, 2878, 2884, 2885, 2889, 2890, 2893, 2897]
    representative:
      id: 2753
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7058308956049255, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.518072902068184, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3782219996478875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.26430836323410256, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.184451642230998, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5512827502397954, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2045985678222983, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9521882261731467, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3716862808194611, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8741758387191241, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5563034562021715, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.231395066381486, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.271282034682166, enabled: true}
  - id: 52
    best_fitness: 0
    last_improved: 28
    created: 28
    members: [2810, 2833]
    representative:
      id: 2810
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7359168981576372, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8045498905486963, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9142016235300012, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.778670098989393, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.04935041381549876, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8902447919002554, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.174652468082559, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5369943666682424, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.175243756193563, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9718165534990908, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.44778033578319654, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2283808329380546, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1188502690478823, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 53
    best_fitness: 0
    last_improved: 28
    created: 28
    members: [2854, 2865]
    representative:
      id: 2854
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3207382207238083, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.64541768918294, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.19151675633898807, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7104684273982825, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.1449128614743653, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.06177403488684163, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0564796098893385, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
champion:
  fitness: 10
  generation: 8
  genome:
    id: 837
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
history:
  - [0, 1.7158645371489387, 0.019725492163839994, 0.17180918489269978, 0, 6, 4, 6, 20, 0]
  - [1, 1.7158645371489387, 0.020831635772363064, 0.1736889281513751, 0, 100, 7, 6, 20, 0]
  - [2, 4.787760034547451, 0.11260343905923265, 0.5896078463066625, 0, 204, 6, 6, 20, 0]
  - [3, 6.260495647215496, 0.23253549554110994, 0.8712287945668437, 0, 308, 2, 6, 20, 0]
  - [4, 6.260495647215496, 0.20784410659487032, 0.8447136320309129, 0, 400, 3, 6, 20, 0]
  - [5, 6.260495647215496, 0.24481795802065456, 0.9191629497429594, 0, 500, 5, 6, 20, 0]
  - [6, 6.260495647215496, 0.18775368440674053, 0.8109368710525598, 0, 600, 7, 6, 20, 0]
  - [7, 6.260495647215496, 0.41832612972777705, 1.1783799278692573, 0, 700, 6, 6, 20, 0]
  - [8, 10, 0.8656711288227548, 2.0648008935077358, 0, 837, 5, 6, 20.01, 0.01]
  - [9, 10, 0.7807744993993804, 1.9539777675744812, 0, 900, 3, 6, 20.09, 0.07]
  - [10, 10, 0.7501750434228547, 2.0126935869686986, 0, 1049, 5, 6, 20, 0]
  - [11, 10, 1.4084213416009612, 2.8663433403955514, 0, 1126, 6, 6, 20, 0]
  - [12, 10, 0.8215821680424078, 2.147212292289097, 0, 1200, 6, 6, 20, 0]
  - [13, 10, 1.0814966515430648, 2.7134393583925647, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.0172267031085156, 2.0502509563559745, 0, 1400, 3, 6, 20, 0]
  - [15, 10, 1.029904991325862, 2.1842083098776053, 0, 1500, 3, 6, 20, 0]
  - [16, 10, 0.9647863631836845, 2.062556406649722, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.9497153109525729, 2.0098861681611218, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 1.0340095941045755, 2.1563479427705357, 0, 1825, 9, 6, 20, 0]
  - [19, 10, 1.7043509628156819, 3.1643467102705, 0, 1930, 9, 6, 20, 0]
  - [20, 10, 1.0746756766817935, 2.646339225047517, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.1016615090548085, 2.5272860709676377, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 1.5469622300581969, 2.9963755423795675, 0, 2200, 4, 6, 20.01, 0.01]
  - [23, 10, 1.5101026192166775, 2.9633831820335628, 0, 2300, 2, 6, 20, 0]
  - [24, 10, 1.054187856516902, 2.268272549266102, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 1.0607420708897137, 2.4898586898915362, 0, 2500, 5, 6, 20, 0]
  - [26, 10, 1.1952815719468228, 2.640538019489402, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 1.3338005056206519, 2.9629614577201613, 0, 2700, 8, 6, 20, 0]
# checksum fnv1a64 e83313fb72ac4c5b
