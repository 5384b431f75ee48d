taugait_checkpoint: 1
generation: 45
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

rng: 10511844220326461733 6960177893622801466 14643163846465759211 13169091180300930337 2496887854362129046 15160909092654984206 679919601488495580 15510925355874950515 16682750381288175855 10715000163541582140 16278128915315429260 5703423899798083444 1976845541965456954 7406661137218829945 5052941518023607431 15078486282965926108 2451439747328779182 6784379702388471512 287218589648142360 223760488514472730 3157732288568944486 11979717129333588196 12244685937784362166 2569571651854827266 8176035794001684082 5427164734338406543 16100721978733419240 6514326643253620516 6316418963249001610 10464679815415507863 17148159647583770316 7166304506696119271 1673848499272590984 15677682871316166221 15661474252666019 10932632891119021845 13119295336274659982 11460826377195337364 3299777754901066363 1538925455660469485 6778856200244458118 11120766520334134624 6089510219393823786 12558420394168398835 10055928653570396660 1388477048088753975 11174568619024833187 9722811615108505582 15697159614488489320 16120476130440483139 2952205981465508268 17099988224539325601 18063807267951768112 4476823700172272722 4020048745044621940 3219443328103774491 17319599288415916347 5614203912567626483 12899454447943459075 14368234921073588360 11911624114321560185 17114825189454657697 785857702691773484 11961094720726150534 13616681602489340814 2190169648959077024 12565448535469437686 5521631292478347280 9704412475711632757 13498258185604278450 5290797279653240875 13850503210489624279 452631720964679316 15154643177898807837 7643739288726954413 16917471738606128190 12523319669098914090 14334067984442986365 1397231168198368299 2141479818814671076 9286720769073420100 10870369331974535221 3298466591079192182 5669332306197928491 10520769160641800932 11085301153448333917 15872914664909588037 16000088437661171316 1521987842032698424 9798051460824123740 4452142906315198542 9476742070160173480 16646681870017171973 828529098944691942 10132555821606645809 13738516555954619735 11063333383186896566 12362980110656076469 15357815558542240833 2203828573917904537 8343813212233829160 4154698353166883412 12182210744749719988 1999094165753445028 14769656298824007928 14550939098252468969 1335349264027671558 5009956158265819337 574991889556086788 11777784778603896215 2095301385950573929 14021136191921558292 5504066817970597219 873556201533680868 10634877710687749504 16337487761934246997 7300139655155359470 15239265468331848200 18094012819987819268 18060180286763326331 11645514821876825763 6722738978196644081 4690188612038197443 2358046914149183963 3866159866860107466 6486792957944142269 6573040280282769884 1701901229900487655 17437217303681481613 6337525113639692575 7745186158822451222 12140597710068319924 1716409719482245251 4659889528648983067 5397354416289278356 15574222185070413749 8341346876893961746 13359461522377545995 4179666372502915082 14720654211656236310 2791275694528989504 10201883947335943251 4509063898881441634 3018476810757159266 10925873960210585219 7434798093436797670 11507579780213789269 13977806568596530140 9085547201460914217 7723218105119292193 11489851469619853239 5253720535717313866 6674087159594973220 17306945940245828924 5686704357962679428 5742271407463297299 10309803995893417153 2770339427654477908 12768348618942504902 15232880608971198269 10294496087887894710 10265695405713566007 7671211427656404220 6825987128014183114 104603997388089901 8316706965164124767 12052573698231591239 13784511631886748201 5284923216689528782 1961839225088916511 5520896646879136865 8313237799859627804 1626554239077988792 8672534951934951875 11606973701625075963 6794997542457442737 15575457833175753569 4716679295864849806 10484980326562503569 8354668984621145729 14511861691444871991 2128464223508102580 3036037218451741565 15728865697554142723 5314864039396570021 10474917161987645747 10957558760388211022 2921918392055515069 8311126962661774185 7510242635809645044 17461321881114069442 6110124812668499968 16177414150456732675 13208213684724535416 3861538690468051829 9976738971187278319 6692541581303188718 13106888215469302794 13943385672522755639 10126524278402681843 3751187083804763056 9942965117674968903 17946335019272684077 14033117233008456824 10930756395720175054 1843718652636202722 7626483490308951257 11405136204148908334 3092612837874088969 8744702073482513109 4652972378877097234 11161691922575952932 13377896722852946646 6503293628654057489 7531590231617134669 10067425164068460485 15577218725536058719 15031352412177126134 1947440101590238782 104008073205967209 5314736657571401999 13735255310947519854 8780699538734296754 6151097090124359722 9716707504664470271 9962934451922003600 1470454454774977540 555170235807248345 12142901479173289695 3596355999206078884 10574936346501607250 10612143976473240224 4356868813175491881 8741647297933995584 12185613109367484691 8610376748909215128 15818743261804927006 3216032260017233514 15726127142335434776 10945944446779482225 18207049729545980229 4334248814775992252 6611227160253185865 17439033423135007508 16268397290781549912 8602600410645574081 12976893467053956176 11226031890152481833 6681134223928811665 7437031262958703929 8320625371402297631 11184005266207294393 4823412763381402612 15284717366728341051 12007934046026216491 2469983575751939886 15695340480721621837 10225218722344510521 12982927864256220873 1872584525704088125 13575585897336664869 9867536555647115333 652818873476457616 14391328846753743895 8742226415256644888 16771895446928157660 9180521755943766331 15299182811933701496 10179409754240162954 3006364884530294954 17424755368373695303 1788129760038930079 12772034623375559772 9085997016227546423 13167619551014232818 11325283004103796121 12923874349042648734 892017649149560582 3296282662202978614 7382924726941170954 10895408154830412916 14129701091423679469 8880068241775514604 6681924139504802609 13630401448293823876 3477222611552182291 4331897255061290204 5679609429201896972 17380368535655184693 12983503995753308046 11087938407840320407 13676361643455842724 13106768281455259335 16047925165414843789 14184034753499474939 17231408121030300480 14937186328054398293 5304833124470264528 16744178903194881542 12814496716001603942 8226839795142095453 5005634521799492006 8668292921810744383 5389726752775787934 8786140476855027309 556681009226850504 10156517210302362543 17380466813074823332 18080612688988905555 14488575009124504353 5259959010098538909 9592858958800603240 186
next_genome_id: 4600
next_species_id: 73
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 6, 25], [12, 7, 27]]
  splits: [[1, 7, 12], [2, 7, 10], [3, 8, 9], [4, 6, 11]]
genomes:
  - id: 4500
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4501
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23930393294620383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4637884451746239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7252250455437725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1433208650523656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13491357615546076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2447566800671939, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9030092181011036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4502
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1555017924352593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5964132910423481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.656175868867613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1325372164841741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5982590531103729, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4503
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4286869256333172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26657025030716713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5361105400784996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7207486522280485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45015422898180635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19309849603096774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1761532449904194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7960339537319768, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4504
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6632162997266313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1362539855352205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08220537812483081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7660968888672117, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28730482556674414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7111491077817645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8680711363030436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4505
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7156384421833981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0122674746094602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0123173290209577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09163500265827296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42683233049205904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3581038898020066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4494285357362211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.129931418263961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2223722486087762, enabled: true}
  - id: 4506
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.745767803398999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13718893135215882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.759398770305864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5380269183830988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5544169599493897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0375024495930483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7111491077817645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7549311105380792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4507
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4508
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8638731285312615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26252266116112694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9506819803805908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7111491077817645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8650555330206622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23664175038651836, enabled: true}
  - id: 4509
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4637884451746239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9477709741723461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1433208650523656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01876762934941853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3178371728397435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20053515622520257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0045431664761129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6790543973760065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34536132398337305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03679238387946755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8777720605153332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14022848726575787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.28208204883664073, enabled: true}
  - id: 4510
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057941726853320774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4846583740858893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4637884451746239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9477709741723461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1433208650523656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13491357615546076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7269564434124967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7116615874179524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15050061973850798, enabled: true}
  - id: 4511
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23930393294620383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1793184325145771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1835843043532197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9477709741723461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.491264789316842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13491357615546076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7269564434124967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0305974481182043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4610237038751325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8187410434963288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580066939005629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4186850624702395, enabled: true}
  - id: 4512
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08053263531550692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8040966742786256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2429152267577168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6316042417327359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3521196405883777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5086254108879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.281296317746171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2623020430925258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15159393666154536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4513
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08190502356651408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7264221226027073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5978380122837237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03806828105802823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35290458642419853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.152751415354339, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5005999470636178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5952745594225584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4878767281844576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.014372965282356098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7111491077817645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1015988897821128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4514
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5858990631672214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08963206216479619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17183051422835982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4515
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1921822292550042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2203301061866114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.468867089421172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3592065229979083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5932952680520995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8198775491217782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4516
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41112674081767897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.146731658524241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8658051786072645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.471674269666518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5515761761234129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37136680416772033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1956668065486067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7111491077817645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.379273387690076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4517
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4518
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0513465632659533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0668559069847054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.644886653180978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.98798606828765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31076164758494773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8356946741802965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7554929425191916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0340714202582646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9061232406389514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4059449550551155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6790674784689279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7910519607898316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08608501844223782, enabled: true}
  - id: 4519
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638357461558014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33071089889614097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8930765319021066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4687878190115145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37253429510331587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5856470124623228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16941061801155397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4132509606583004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8718334593598442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2643435517937924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2848174287571028, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23402544759205063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07511986841203604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.515885410861387, enabled: true}
  - id: 4520
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7034762411724778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.346139678963271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09422472948662403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1610881135204665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6773713902776721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5995265751451846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1267549353135256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.567556632968166, enabled: true}
  - id: 4521
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1419954328366838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.821165332932396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.001699122982024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21654221339252278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.784238141112263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22886894577438566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.970017735115577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9134189756089754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0828074801766947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7434290765561824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21139113501809736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0412487045662542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3451801054138619, enabled: true}
  - id: 4522
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8294446776584934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6430727522756987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7034762411724778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.474288441433533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.066239980290847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.346139678963271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3137284626846087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8356946741802965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1610881135204665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7578640981946545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38995235827225616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06584674520022027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8016603574505217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.567556632968166, enabled: true}
  - id: 4523
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6980587503433804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.644886653180978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5455091771399875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.346139678963271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.283251384520359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8709709428699839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5459728979739565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7578640981946545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6790674784689279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0341750431304573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5554178375413725, enabled: true}
  - id: 4524
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4729341437862984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5775905466961635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07769669455942202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06809096385207952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9753616206723631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4525
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638357461558014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4603379986625032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5245062424182745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5677600583284411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3273688613813253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4515343554834437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6439320800565708, enabled: true}
  - id: 4526
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5242614179980583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8838747919524566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.153499027923044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09297020987857757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9235701772539655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2609724617820355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5610062216312711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7767984674945274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4053959734919106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6439320800565708, enabled: true}
  - id: 4527
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638357461558014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9945752424673344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9052552778508806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8084409875003593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.722317687294748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8757432494901864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9213834023540796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.738863395580192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2226136836088389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1113256979684465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7965543717772603, enabled: true}
  - id: 4528
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.001699122982024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4529
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5406403016735397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4887957692044371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6687849743418669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39052269864979094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2148073721918475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5737478321124232, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8758175201388648, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.889554128094926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7622196869435307, enabled: true}
  - id: 4530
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6789821124129032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8480594832892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06481883631448454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.312093166225488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7340050614539348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.484908155768518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31076164758494773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4059449550551155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5121156503526851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5554178375413725, enabled: true}
  - id: 4531
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6180830409774583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3200508107799696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6430727522756987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.644886653180978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.98798606828765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.346139678963271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5687188824583334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8356946741802965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2745123000049765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9061232406389514, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1671667496344883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7578640981946545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6790674784689279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0341750431304573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3806946256017235, enabled: true}
  - id: 4532
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4533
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1495840636775405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39239683950634624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.484908155768518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5943533157390823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.092293827807188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.408945854688444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9338498944209794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5121156503526851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5554178375413725, enabled: true}
  - id: 4534
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638357461558014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.829016851484726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3022194546806334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466904503911328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5937384100004939, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4086685575083078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5242642437961411, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6439320800565708, enabled: true}
  - id: 4535
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8294446776584934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6430727522756987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4682096113116718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.474288441433533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.346139678963271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.895597387575357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5687188824583334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5212123587973903, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4391951142280972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1610881135204665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4874113739194126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05245053232188912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.122980625532599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4948409489953942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24601026039474988, enabled: true}
  - id: 4536
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1419954328366838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7893518458795863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.306034736824173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9182777724594526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.970017735115577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4421380241556832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22967206202188672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3273688613813253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25740028550940386, enabled: true}
  - id: 4537
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638357461558014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.792945177142381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33071089889614097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37253429510331587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.232424874786054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.528869869100292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16941061801155397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6910108001552528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5632944539406415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3273688613813253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15590780577816382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7515797896234038, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7063072478086041, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1016475461306644, enabled: true}
  - id: 4538
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7293770159110481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9161948497836019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33071089889614097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7034762411724778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2332812458832243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.540987454911394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.628890523948278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.570718996589413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324831816864003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.905948190577797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.307939901906119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.232322980808109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6167263864446332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.746011275643426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.62029299136041, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.515885410861387, enabled: true}
  - id: 4539
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.969586274924061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6430727522756987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7034762411724778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.474288441433533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9327088077547041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5687188824583334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5212123587973903, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.612883542176784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08056768723445185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.590775268191869, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1610881135204665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.785107969696596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.746011275643426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0311689493001905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.567556632968166, enabled: true}
  - id: 4540
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7018000179046991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1495840636775405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1047849254930004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.539001029830591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03119105380470144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.970017735115577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7434290765561824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8901223432430829, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4541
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27331625992858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4785774245848318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33071089889614097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.105994624875658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9218034326119371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.159119339771181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7325873458733791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.624281376958497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.404035385551669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5662930684120687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6439320800565708, enabled: true}
  - id: 4542
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0668559069847054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8254716310870827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1643644634152743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1610881135204665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8866811021793265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5360126183475543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.746011275643426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5007532480317178, enabled: true}
  - id: 4543
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4544
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.714932138495986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8785861968827504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9636219021283507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.650623486497339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6894623730126433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2084213421448347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49157432284913316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.952101944805216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7195640521644564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.515663340380206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4675644568695525, enabled: true}
  - id: 4545
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.713535394681444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1506365300912327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7908317730685537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8130064835553092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.424694449495506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26453160192032465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.409638310719777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6749203343568037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.503359195390073, enabled: true}
  - id: 4546
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6427535097699204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.541764805551527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.934031367033637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9706543171837321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9903589563717055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5125503343373857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.751113522155024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.236009714103453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23795088765648387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.790337802291887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8973941390385878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7626757452029267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.227896529614348, enabled: true}
  - id: 4547
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4038053063180707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6427535097699204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.541764805551527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.064955232512413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6894623730126433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25361894350324204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.734216628072703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7462428687324065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.762044872182885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.236009714103453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8688997132442657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4875367996582165, enabled: true}
  - id: 4548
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562432070415569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.202298360227398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1427659684819105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.745837994537867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6182543969097827, enabled: true}
  - id: 4549
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3960079401504584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7819295577904353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.711184536874514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10099915717142816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8581125564471421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.353103704595069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.896530562568006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33920327443944565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6559547848256225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7065871805503604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6285212976248187, enabled: true}
  - id: 4550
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
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.928967998330038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2488108710617887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9540330693661367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.914169314298365, enabled: true}
  - id: 4551
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2382958830315947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.068595840878419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9636219021283507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.650623486497339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.72187734123391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6548100267540795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.347440166855286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9772647840441615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6979442188046376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5588191429653193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.234812603697413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4675644568695525, enabled: true}
  - id: 4552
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.344517588294516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562432070415569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2419400409307286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.728361687255513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8581125564471421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08453459998557356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5507919082234082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8331390973724704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4553
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1931061472059445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2561822474773252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6526898796363829, enabled: true}
  - id: 4554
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.595079667020377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.290170497922415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31076164758494773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5125503343373857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.022144421584905483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0372341945159885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9839136808460398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5003689390017971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2806502801607982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4555
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.712032574769793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3456909762133864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7171995948221259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413438157967221, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.237793429636972, enabled: true}
  - id: 4556
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6068622288294434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2419400409307286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.711184536874514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.728361687255513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7803058718186955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.353103704595069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7065871805503604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4557
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60269397522409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.541764805551527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9076314295017087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9540330693661367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.236009714103453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3586837013929656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4558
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2784711359920913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3658229116169769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0761843706341225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31076164758494773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0737913347264054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21793054666303757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5121156503526851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07054556076348917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6182543969097827, enabled: true}
  - id: 4559
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4038053063180707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.089978895354551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2824686526437643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6894623730126433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5048352470280233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7905373633193362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8581125564471421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9042999537780811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.353103704595069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6559547848256225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.969041754662964, enabled: true}
  - id: 4560
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4413759183908228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4089875383155683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.650623486497339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8745368599594063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6894623730126433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.206475110304346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35462012501919793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.536570532415637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1965384944325532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6218196048683207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1846861253988417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5866351962784225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.771993003196966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4675644568695525, enabled: true}
  - id: 4561
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4413759183908228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6845720734648373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.712032574769793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.125552584842993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9540330693661367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6261293435284379, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9083744767709062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.771993003196966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4562
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4413759183908228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8930786963341957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.712032574769793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2278832798785193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7014750570068315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0707287178897584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5678128309184842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8005100105515859, enabled: true}
  - id: 4563
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.377961284185138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2488108710617887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.288651247126435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1095106868026043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9342937542606349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5510690934617996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4773128082728997, enabled: true}
  - id: 4564
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6930873236522848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1373772064505503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.069878698097161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.064955232512413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6129945756595094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3358104055324702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9586697732374048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2816118177241196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8973941390385878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.214017572871626, enabled: true}
  - id: 4565
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4413759183908228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.954141085546612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.712032574769793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0018902820740377413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09061676416489661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3486328647175174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4566
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1701113022593668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2488108710617887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17820699467545564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9540330693661367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5231352619710778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3732417363172058, enabled: true}
  - id: 4567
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18203564718319543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17031265690613506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1889038407704908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9789352390098123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.728361687255513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8581125564471421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7014750570068315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1408918779721464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.771993003196966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7065871805503604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4568
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4038053063180707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.068595840878419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9636219021283507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.226847478700279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1268188116316376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6894623730126433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0504250235073798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3334510175825892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9030397480448735, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8852373587452138, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.747695307715034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8176193176984557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4675644568695525, enabled: true}
  - id: 4569
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6297055255920014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9540330693661367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6476388777289118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3234892098348633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4570
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3244348220127504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8602945534688136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.711184536874514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.728361687255513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8245268146420022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2366010827208855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.353103704595069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5030931226539475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6559547848256225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8045498687083996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8936299772934003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4571
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4413759183908228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12765788292571933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2617165594400028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.56242343668778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.712032574769793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.254939390452523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3745843751363913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28307568522250093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7593796147175083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6218196048683207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1846861253988417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.771993003196966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7595057953523903, enabled: true}
  - id: 4572
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.541764805551527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4770529004978747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.064955232512413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9157070700785462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.373130575866164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.6203421515374252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.710246190643268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.353103704595069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9074688951232168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8973941390385878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6559547848256225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7065871805503604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.890492209247066, enabled: true}
  - id: 4573
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396375142931137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6427535097699204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2019962359377367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.7805607635945355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.05689492704526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.236009714103453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2816118177241196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27473648756063884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18474417255904463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4574
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.527279386665348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.503197148470717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.064955232512413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5076870832497327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.112875704464594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47949851408560173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.677646192181338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.875963420818346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4575
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.028967542150611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3989815935085066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.812921575178394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.697104000805944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.710246190643268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07720778653194993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2816118177241196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8973941390385878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.875963420818346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4576
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6772610669603623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9195036360407776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4576463781373747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.021668922179589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9984755954563123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0563267024063852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.00015906150954259068, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4675644568695525, enabled: true}
  - id: 4577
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4578
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5901062889402673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7289553068532348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.492442925454563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24231457826933364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.333878826119412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2885189369862799, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6965567345940474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.673982041901257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4579
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.108985552427435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3268290492029328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0794865904282879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4580
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3987779359602801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7289553068532348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.047245994494686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22789188773353053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2708391324073225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0321391324338631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4581
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4733689128866476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24155622514134545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.694335573524977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585282195098122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47621856499974297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04865135672382437, enabled: true}
  - id: 4582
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.872080599347498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6020276872063719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8313635098071266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4975821097651697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6712654348326327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2708391324073225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7251399929520197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16408805204197677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4583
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3663354139500634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6207630302649514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6814131126855352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7573380611890486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03583482885652062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8033885390731937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9794771706070711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5626939505659183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4584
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7289553068532348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02048170510601932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8500897384095429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7549785187065035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7910405869165236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4585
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7884161328969956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7289553068532348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.483650230946379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.260766298773725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1554345786892245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1486208282985095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9906867199043096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7901044291974721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1867024040069705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42994465527891423, enabled: true}
  - id: 4586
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4908573288944076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.219191221314331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3970359225164066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4091920321280382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.309291686138416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32975715664795624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7407253577024162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0206407424745683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2597225431431016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.956790011624621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4587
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6440735567347877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6141852472123104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.219191221314331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3970359225164066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6814131126855352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0716293599798876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32975715664795624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2042556064059985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6269712064541371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.956790011624621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12876797866740253, enabled: true}
  - id: 4588
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.546768969989853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9441981730495548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6869873079529465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2157434620850391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5834070213277257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5039611117167206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9074696496594631, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5875582170994083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4589
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.378823734638753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48593846813027675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3970359225164066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6814131126855352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4097721349805452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8096048881055213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2740028168111097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04150226924747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6507442476336582, enabled: true}
  - id: 4590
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738849364134596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7289553068532348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7107921895356477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6160993462135331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17488593506499128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2406654324456485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.578137433236519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7846679898709549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.936785032371917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4591
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8374388195004987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1179075954061632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9999960614258061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4592
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4414841416601165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4908573288944076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.219191221314331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6069048152427183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3970359225164066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6814131126855352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4840341939187627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32975715664795624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5265706656422269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.956790011624621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03442119405883656, enabled: true}
  - id: 4593
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.848008497897566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2708391324073225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3892414155968369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6217536299890841, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6216402296144526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4594
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6647186966395254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7800136046964566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4176745101598647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24933026657582835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115980143660316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5557126852248839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4595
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.219191221314331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2630787127546742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8178842408781268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064180181842694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6269712064541371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9312610301821174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2793113872741661, enabled: true}
  - id: 4596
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3232461946211664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7997485076470615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3289516184622583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32203684387205134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.398336061923364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1873399822061215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7776981639859643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4597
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9853319143689563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6481797737685744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9928393178086519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23437607823974804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5293423002993392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.975894856103972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.208979473481565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4598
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038033850772046296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3677101913249465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4644627706092994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2420019519895953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40522120221414193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7839166703314091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8003765648574364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.74751042839042, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8935877162130275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1693295121108711, enabled: true}
  - id: 4599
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3635441528780623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.219191221314331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6489186125989983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.117161021171752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6814131126855352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2977459048447868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0409790553531089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6269712064541371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [4500, 4501, 4502, 4503, 4505, 4506, 4508, 4509, 4510, 4511, 4512, 4513, 4514, 4515]
    representative:
      id: 4414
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
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.06976082622707391, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5539536744943843, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2842259819453155, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.101015718462206, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1994563551008781, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6803551986548677, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2440335638533033, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.17870514195795506, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 44
    best_fitness: 10
    last_improved: 33
    created: 29
    members: [4518, 4520, 4523, 4530, 4533, 4540, 4542, 4543, 4544, 4545, 4546, 4548, 4549, 4550, 4551, 4552, 4553, 4554, 4555, 4556, 4558, 4559, 4560, 4561, 4562, 4563, 4564, 4565, 4566, 4567, 4568, 4569, 4571, 4572, 4574, 4575, 4576, 4579]
    representative:
      id: 4476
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6427535097699204, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.425959930410369, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.012344902412417, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8702471921462811, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2210549648348423, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7649544233555748, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8973941390385878, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.05919588808743792, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 51
    best_fitness: 10
    last_improved: 38
    created: 33
    members: [4582, 4587]
    representative:
      id: 4472
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1422741734880755, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1976688289885793, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.878504555654591, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3800245968036928, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.01992427942406516, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4228882147588922, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.2196413277579303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6584114968119361, enabled: true}
  - id: 60
    best_fitness: 5.207548194448895
    last_improved: 43
    created: 40
    members: [4577, 4578, 4580, 4581, 4583, 4584, 4585, 4586, 4588, 4589, 4590, 4591, 4592, 4593, 4594, 4595, 4596, 4597, 4598, 4599]
    representative:
      id: 4489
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4967410638592051, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7838754259436651, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9937634970881746, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.5855827290264863, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.15297439166860904, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6814131126855352, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4029466474500774, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6205833329923398, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9701476105668365, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4111916642441784, enabled: true}
  - id: 62
    best_fitness: 3.9868232408090902
    last_improved: 42
    created: 42
    members: [4519, 4521, 4525, 4528, 4529, 4532, 4534, 4536, 4537, 4541]
    representative:
      id: 4442
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.136048844441701, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.1557046447184636, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.05116406068544849, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.07877837404286858, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.297863191657041, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5854300042219953, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6502562533826215, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1339651732234435, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.012871225980012724, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.29918018141515, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7940172144748872, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.043595024950592, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0021078288527432, enabled: true}
  - id: 64
    best_fitness: 0
    last_improved: 42
    created: 42
    members: [4504, 4507, 4516, 4517, 4524, 4531]
    representative:
      id: 4407
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0193995241090648, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.606661233816779, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.159784464519168, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.636408166765957, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8608454449983114, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.260616312440852, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.041973912672368, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 68
    best_fitness: 0
    last_improved: 45
    created: 45
    members: [4522, 4527, 4535, 4539]
    representative:
      id: 4522
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8294446776584934, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6430727522756987, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7034762411724778, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.474288441433533, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.066239980290847, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.346139678963271, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3137284626846087, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8356946741802965, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1610881135204665, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7578640981946545, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.38995235827225616, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.06584674520022027, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8016603574505217, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.567556632968166, enabled: true}
  - id: 69
    best_fitness: 0
    last_improved: 45
    created: 45
    members: [4526]
    representative:
      id: 4526
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5242614179980583, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8838747919524566, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.153499027923044, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.09297020987857757, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9235701772539655, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2609724617820355, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5610062216312711, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7767984674945274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4053959734919106, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6439320800565708, enabled: true}
  - id: 70
    best_fitness: 0
    last_improved: 45
    created: 45
    members: [4538]
    representative:
      id: 4538
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7293770159110481, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9161948497836019, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.33071089889614097, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7034762411724778, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2332812458832243, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.540987454911394, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.628890523948278, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.570718996589413, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6324831816864003, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.905948190577797, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.307939901906119, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.232322980808109, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6167263864446332, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.746011275643426, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.62029299136041, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.515885410861387, enabled: true}
  - id: 71
    best_fitness: 0
    last_improved: 45
    created: 45
    members: [4547, 4557, 4573]
    representative:
      id: 4547
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4038053063180707, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6427535097699204, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.541764805551527, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.064955232512413, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6894623730126433, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.25361894350324204, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.734216628072703, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7462428687324065, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.762044872182885, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.236009714103453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8688997132442657, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.4875367996582165, enabled: true}
  - id: 72
    best_fitness: 0
    last_improved: 45
    created: 45
    members: [4570]
    representative:
      id: 4570
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3244348220127504, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8602945534688136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.711184536874514, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.728361687255513, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8245268146420022, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2366010827208855, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.353103704595069, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5030931226539475, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6559547848256225, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8045498687083996, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8936299772934003, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 458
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
history:
  - [0, 0.755371037383564, 0.007598998639916452, 0.0751546427074745, 0, 67, 5, 6, 20, 0]
  - [1, 0.8202174319568203, 0.016912241444670205, 0.1107857510568161, 0, 103, 5, 6, 20, 0]
  - [2, 3.7933975913601827, 0.054244710201046216, 0.39166249155061683, 0, 258, 4, 6, 20, 0]
  - [3, 9.999937510772849, 0.16129312990291278, 1.0662539091035919, 0, 362, 4, 6, 20, 0]
  - [4, 10, 0.21634342975586957, 1.399500479423599, 0, 458, 3, 6, 20, 0]
  - [5, 10, 0.38018443902283944, 1.7420754163225771, 0, 532, 4, 6, 20, 0]
  - [6, 10, 0.4083885826809936, 1.6106626601249994, 0, 600, 5, 6, 20, 0]
  - [7, 10, 0.22154364977114505, 1.1532920525149526, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.4153998021323405, 1.6138041106418377, 0, 800, 6, 6, 20, 0]
  - [9, 10, 0.8382931309757343, 2.3336554619101135, 0, 900, 4, 6, 20, 0]
  - [10, 10, 0.524332204158713, 1.4429081564989612, 0, 1000, 3, 6, 20, 0]
  - [11, 10, 0.4166411860293785, 1.5163038107774969, 0, 1177, 2, 6, 20, 0]
  - [12, 10, 0.3517157167389676, 1.3441643522388749, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 0.41263856563812723, 1.5389021766498097, 0, 1300, 2, 6, 20, 0]
  - [14, 10, 0.3609015791502298, 1.5996998183197217, 0, 1400, 2, 6, 20, 0]
  - [15, 10, 0.3363181769798139, 1.458713330623147, 0, 1500, 4, 6, 20.01, 0.01]
  - [16, 10, 0.455250900164726, 1.706975135919448, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 0.3614124184564401, 1.5906382457607688, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 0.3690835142979143, 1.4635967545530517, 0, 1800, 8, 6, 20.01, 0.01]
  - [19, 10, 0.5971386710606261, 1.8437750998651852, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.5704186554902146, 1.7729340589905183, 0, 2000, 4, 6, 20, 0]
  - [21, 10, 0.6113058942218434, 1.9483509976483615, 0, 2100, 4, 6, 20, 0]
  - [22, 10, 0.6491518868562552, 1.9953133765558524, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 0.6480886015180732, 1.9744463543321606, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 0.48595604496476297, 1.5555044412611305, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 0.5469710015277625, 1.60422765707953, 0, 2500, 5, 6, 20.01, 0.01]
  - [26, 10, 0.8060465691438055, 2.1055770249355548, 0, 2600, 3, 6, 19.98, 0]
  - [27, 10, 0.6294947797627585, 2.14142133337376, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 0.5788024011471852, 1.8066211291106389, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 0.5312970897711378, 1.8712593241798632, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 0.652538574785207, 1.8796873740418378, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 0.5517692018143229, 1.5991100987297306, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 0.44870800923206283, 1.7622293930244608, 0, 3200, 6, 6, 20.01, 0.01]
  - [33, 10, 0.5490974703108045, 2.0023809004207087, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 0.7774458321675988, 2.49712470513567, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.3818542860202365, 2.907894914129736, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 0.9708348583024582, 2.520092386693064, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.1593791765983963, 2.72044873642288, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.6271685246086582, 3.2992682392140367, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0684973404316898, 2.700854763606087, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.2878517867744095, 2.96857653745454, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 1.0011497428136535, 2.6772239776032265, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 1.4790640788447262, 2.93206480500047, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 1.2398376267770594, 2.6672031558359124, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 1.4499575149624528, 2.8737717174148516, 0, 4400, 6, 6, 20, 0]
# checksum fnv1a64 9f38e55978347ba6
