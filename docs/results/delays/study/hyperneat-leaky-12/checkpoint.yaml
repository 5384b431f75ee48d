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

rng: 9580885393051433726 2739183473990159552 8312348834864736608 11579549151696328020 4874790633983666665 14667636272295273254 3089516629391516059 742992866249778573 4254171342711698262 5935025901265251129 10824597978090235906 9366811082394263797 15317389101907588752 14028293492081458662 18418873577146036292 8423690323516113989 15810592608955924695 11172146523261871703 17951881504132772214 1909626191532576318 13192623228605117539 9186287788416758876 13249816069498830490 18440617584585940152 10233769926231369857 7240713425930462160 2978006706666356359 16536769694454762319 15937572277483162053 8301994488128421440 15734268661072633480 12179885188059009987 9751667466948627211 17092113271376099402 10489264147526463242 12198244578203980392 321430855707689906 3176160616703706149 18007260646106548240 12296076837336355095 1558174970807414881 2119956266731183475 8317088832852503400 3535030756279902407 7097967618902493752 9462999698085318249 1078271738457494676 17603155246256560188 10084018841831778160 9416277279898666324 5264153528462722600 15022432279736143447 4050379491894773245 1475902915310532674 11776448386610354504 4930091904619465959 574828559389425239 10395331503260978450 4756982284968736096 3523987946510462062 4828463771369142954 15343901235398975843 7781812525515190124 13013116686484191991 1366487319290821221 14690468838686796329 8858515733822098111 1296168879122987179 7246784638467432499 5402875762304130395 12025811146581107727 7381269199946475647 11638180604140108184 9992826072765329109 8569202134920271742 1140444732647799435 5885405064181552605 9330875065082083279 13463766312997677687 14668871451239486101 16283132554145723265 16418623177441373726 6270695263194579154 4985283277876728033 16126721874350207005 10008171939669228047 16650504970239999309 8889903352764745512 11790949958542551216 17232256373022560704 10418847930917485949 14160658392692151628 14565793895809710081 8779621724618409612 8937295614113242088 16887039432010106380 6876737674556232228 16345654822084225438 12828884727325743987 4420323128803558866 4823880649682140651 7546777360291414955 10520288961132294254 9165219694616385879 3591749873532224036 2676182724542860845 14586411091028919940 3411153236994141928 10666713468244913948 10501754485068333152 16613792443343928413 1882751722435064549 9834410527944119034 10215953141905610338 5139354627109117532 14661823073838050898 5114200981522840457 11204781673849972715 807793440140875815 2402936123660356024 12862837321955690976 16647391914935386353 1616216878343769286 9660816208334430518 10641404496328260070 2698664357862852867 16603289417124524662 15768128835980945354 16466193701016173831 16488043914404211419 15451739904960570501 4640554757724367936 1696730852676095210 3548009511451891035 874679683149489465 9933271624490892094 13240881207411791488 18015581002556893827 8390513391536201003 12992266195202178755 5645418106891265364 9157363673528371083 12466308810742903737 5911880357043793492 802462235195175948 3918711820041341648 17612213783757493396 2891442821793645774 8317205995071959082 3161665649470193699 17963677633126556871 11493100695118486066 4859240948689150662 1354851902842247747 9572219373944942076 3942754817024372070 5328012366062269524 889743524153889015 7279678942957747508 3623236909938641017 10547554616763002866 16678392188623465964 5616715582232483225 4952118209755220296 17412921515370989941 1748847352541741164 1422847704592936562 17686553521186432990 7970523460659866722 2079320415721442369 15208974089619210564 8875693138707442048 14201501278271912541 10396499778490779926 12902804537976374168 14288477015514779485 7414605298978088296 18294354960614382258 15849431546138002201 1172758568316386561 5500577297271863667 3554212022550721525 2511394334868726395 5497230037209743677 6191467000202958139 5037185725231020737 16851790796178448353 3123022191761639320 11251122587571118364 9689408429929935836 1143516014202505135 18108821162316975650 7605583780788391437 5515599048447559555 12676187529649460946 2110854504676623339 12903176738610125139 6284742402055023720 3690956775091998717 11912860411923394635 6247666470673499090 7580456001473718150 12299663098646922262 10259550289151387713 3888113851204953092 11844451367651896457 6772476672725683190 11478359175211465102 14350253581422587569 7717467140219575710 14197219342578041022 11484209823696211955 9203665120143023619 11142933152720656980 120525304432907708 9841780416540033034 4035036629412209361 13627289234529410952 13955717692724633246 5773917254354862004 18322198259413029539 7941871835339683514 13546350418581560384 16308713171722649798 6702784667586465745 16656501970990565280 8393291027895132504 8048480522371241441 13559776050899466774 9645411785303544296 10566598430271920409 18118931143081029329 15110464830623312815 7140876184465344396 8927068119244504097 17657046021396035933 11563712268969657922 17686168834735523154 10027473471851474040 1319790277727479067 17975517521328578357 7571002407229293771 1085092189037348332 14281500004814433347 3785641031851948044 1409348510165628791 9263957860647149432 15760418917116978041 10823039486822832981 16839576877532210101 6047996063655047702 9553770077952754188 8683353781226630320 11791881291543041643 4961342107079860521 1272679243377085569 4226910065124139965 9770500458098896246 12793152674773779065 1687068543104507239 3027844706657252940 17051921275334468572 6024120733383694790 6500196196725063246 1461971407807075668 8252506335197462276 4344033807272302104 7712294026094803874 9804286724170127338 9222031482952382019 17971396056617584077 4784096202929539053 6005155455641578016 13526116874685939082 13417337221646402915 3120329437825038366 1061512401301719980 2484411548933656372 7439254100625533744 5842404775901553387 6601373144165555785 91285449858117669 11119508108339907696 17739562468651133245 12031073250179381445 9179251608572090528 11196254492785144845 17799373795500614712 4077500385391465501 2486653032991808026 2314873851276366395 2671168557173849816 14707945325971418984 4815854262881690144 6749778404290654573 7335264375183048144 14777386975923341236 5064245397715919249 8498691703244477143 14117824368780501787 12990055454627556298 14795037869336356708 12277573285051720589 17069278565434404813 15378347725053090007 6591653393869883605 300308071166676822 10077415808147023861 17683378127618323635 1168341836305781123 6749124420376748098 9158880299272450073 272
next_genome_id: 10100
next_species_id: 17
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 10, 16], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 7], [1, 5, 8], [2, 6, 9], [3, 5, 12], [4, 5, 10], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1792846335858815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0273063991929402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3716022216021386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1890000100582112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.086627723196597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1904309365279278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43195717875817286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.445906063147886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37048298454164863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.307279015664302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.010763064762565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5170481078671947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.216918347108917, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6195420118514753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0938812449609108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8206016087369752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6050462665805025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17132252590741603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.679575164268979, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4789607766635269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.757892019237468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33154071774418475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.425277699788856, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5742458248446947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25004052069370597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8877930419452781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3419394935639712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.723943922385311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2352356322081161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6446798007499956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6983657685727297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8979778673743268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120685514201981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2633980253629594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113028430467994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.428828338063985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6452104448563778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31732745689411646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9509613553124117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.699971352318981, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6102773637411694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9893107044833238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6017672048094893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5170481078671947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0522095781919574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.748116666672302, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6209342206074606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43224384871107613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4831039917793842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1300857485693205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35163738911335374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0459509001966443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4106017392593966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46822874601528863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6829634097902517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1890000100582112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.391539267471724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.063933672740735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6677313752818019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.450694245687539, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8877930419452781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8198441196892468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6664375841140018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46822874601528863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.890271852392239, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5675198135076482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3716022216021386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1890000100582112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1904309365279278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41006582437224454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40665432610986807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2382940107019134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22322860678822337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3588587760372721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2117684488361917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.104424168271019, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.726337061082736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44251478030576435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.029938240287627, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.394306099632013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5695408364319499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6403385925994536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.025269542649212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17457914591207724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4168598431123427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5571949902331079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7066837063535929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006511094945576779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4831039917793842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.008466548165295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7701489963211973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6664375841140018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0522095781919574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46822874601528863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.519449097465087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01410656219441575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3875513955519838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8206016087369752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6033378616980569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17132252590741603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9915787124442441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.46913775586151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.557758567737334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38461221722047184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3158387223859744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9212782016501625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006511094945576779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.9009100167540165, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.310639720368102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6195420118514753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3875513955519838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7791602144128165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30512192143521255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2147049350699017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.076171977540072, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6830986638807486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25004052069370597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8754987563567946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8113214029922042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04435621942162915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.514019606422797, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.545994834309134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.025004755544491553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8047900643512085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.09900425516649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5720101195978244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.128215826446044, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7456257593045461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1454612191906626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9746809242496572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2634408725537085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.371213532802198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38461221722047184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8241332952022034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.022726346941133846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4557688027391642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.757892019237468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.428828338063985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33154071774418475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5695408364319499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4399074376866168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5675198135076482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3716022216021386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1890000100582112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717656391342165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1904309365279278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4360811901670772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655540331443224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5261222399667953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8569686389450073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3459094026164984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6411381091697592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18668285218093272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8950794063011658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6380463927843136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7247933445141486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7857677380999746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.31963949832081, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7469836717842078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.842489724516485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7771427235382364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20284212219944475, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5073154064370563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.782769099697923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.148088372955538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7782297530734348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8877930419452781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5043983163275594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.192570935645906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45778448399032934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9748745213592471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1755112090311064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3459620991796934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8950794063011658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.010763064762565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8091140892012474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6717105788658508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7719507656671261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9085375105455484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.31963949832081, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1012902997554375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6256035234730475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15532992029407697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49784676828172353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.605989967621595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3080976415524377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36644996399164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325139219021904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.697373312077599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.9009100167540165, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2074903636866554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.248733200528968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0101715051427929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.707028564715017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0040030907447925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8003262906562674, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11640228318263673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.557758567737334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49035791041290033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9599682594766352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9748745213592471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.696714954842952, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11640228318263673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.557758567737334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4376076997443967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7066837063535929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9021329079873874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36535207188282914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6848558852621747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.004607216669064718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08362639156195702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.131306413777569, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3459620991796934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000514244083406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.054910957307177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37299551051277174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.642544356268268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.009622277701681115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.31963949832081, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9864133441198957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1145007877097708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9748745213592471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120685514201981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0741712156071177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6069837939497627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14108291939963066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41835398429801185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280631873778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.688568888342935, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3840715462174102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6566562853275667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4137255614711304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3803166700378833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3833553239683841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9820367751142416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4831039917793842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7411000132636072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.467219036346034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35163738911335374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6664375841140018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8113214029922042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46822874601528863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.814446147316937, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0045863476664887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.137390843161698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2397428308174145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7690171085691078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6103878047616672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006511094945576779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8716401432230034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4831039917793842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.279047692682416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.104809344389409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8113214029922042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49861989054859684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6531905861161235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45832067320529296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8691083746468371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655540331443224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8047900643512085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5643526182033269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19553503814100615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7217467360811147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3083772942903957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.304283114643338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5629663093643658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8877930419452781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.777792766342324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0155947459983221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14432348106153137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9748745213592471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9770487769492338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2902930253405032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.997174691600527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011669958884167775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6411381091697592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.275537138792833, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8944065658718526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6640912227706615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3875513955519838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8799442348766477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4903917177514163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3914675978266119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17132252590741603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4137323868494156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.150961861714287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03497994828592743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8858761260833382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.320523105666783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12318457386444237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0809682710783193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11706918377127795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22322860678822337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0522095781919574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4838676583173357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.691015883263627, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.472753222389528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.870573553863303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6563858399995992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.420997257276269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0522095781919574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6646882897427016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1210348013588811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8275726773951937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0450086840741304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.83226808754035, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.281096393167485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6428052156645012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4956783849399878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9599682594766352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7617284222970326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.045367647688577, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12147143986333786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5195656564370895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.820825477717529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7333963480609271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21417307347117043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14108291939963066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.456141839447898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31968305379118267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.798797501567366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5675198135076482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3716022216021386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41574403453959674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.555395119961099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5732898036090632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.643230033592829, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.35536790121571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2756422848617166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04701722591760649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.326579221740012, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.519449097465087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6195420118514753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.784538802872116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8690734253523145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0315699157164415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.15756282722665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17132252590741603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14699967533521555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8473785583119444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3833553239683841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7708951511400262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.371213532802198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5550777537395883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.5689874051186425, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39705925281005516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9876858445906415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4125639783962034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.304283114643338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.862247860681661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23077530318753955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8979778673743268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.371213532802198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113028430467994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.379402039186856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3225062127735246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31732745689411646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15626930832194802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43195717875817286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.029938240287627, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2887514517145457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4721123041074788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3803166700378833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4800941230724788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9340996788726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.57339370967273, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6256035234730475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36206917165828734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.550408497443863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.019001345182055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7784631133071147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5215459285243342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1481181100812298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3459620991796934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8950794063011658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32276333969864957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5965231290831536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2035387721086392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34995034236629574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9013599498030864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8877930419452781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3290003163167599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9599682594766352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34384398897828317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9748745213592471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429012578833894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8188480654077241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7937044750057993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6913862667544166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04821559012505283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.415045254388244, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6256035234730475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2366765400144057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9997850423073373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2128744872138015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10033560409293676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4027200528314845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.507166127776285, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.355139310980591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.820825477717529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45778448399032934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.619667376460092, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3459620991796934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10508352496720696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1395897978045273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884315547890691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7742707927924046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8670243364418135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.31963949832081, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1765335736810156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2895137601910744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20923446927155256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325139219021904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2874497575571427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3459620991796934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8950794063011658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4502078955609297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8415766291644209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4904182900168084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7742707927924046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2755757059293007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.648074151980158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.31963949832081, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8979778673743268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.711272596983295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5314881768312443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43195717875817286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.699971352318981, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.009338493577831564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5122422731499463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.820825477717529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16876917123710694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5859951630389548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.9009100167540165, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.897527774096475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6195420118514753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8403915754750644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25496452638799094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.086627723196597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3681398880598672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21550858094853886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4169107268215806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14791164181031635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.130707790391321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.870573553863303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5170481078671947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10785440826689177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.802478609056798, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6256035234730475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06404984293090224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8691083746468371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.414804932252913, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0222256573263984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.603310524482609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.33896801856052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6367779369037652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22322860678822337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20325139219021904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006511094945576779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.9009100167540165, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1848709598847793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8528591492197835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.820825477717529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38461221722047184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45778448399032934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7276718938647115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44471803997636244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.119986134349553, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27922036310867115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5122422731499463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.977904200155328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7832877438583405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45778448399032934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5509759190463961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2919914340301009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5406218659578462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.820825477717529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45778448399032934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.196494951781826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11640228318263673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.557758567737334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4881253697676704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3297462526777113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38461221722047184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3855043851092763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7066837063535929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4027200528314845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.6312582464889775, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5269695250860553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.248733200528968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.425277699788856, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.082764324047005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1614127894617785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.789505697216218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.445632658112756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.029938240287627, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8467479696605952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.820825477717529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6745245660482326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1511186849990915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5675198135076482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8877930419452781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.145123537383399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7525025195283748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9599682594766352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.817773360973596, enabled: true}
  - id: 10096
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
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2783068829542714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7878878384878486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14108291939963066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6411381091697592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.361815950213811, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7573591733835792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7187097464797989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14108291939963066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5314356251690695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.030807643659737094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655540331443224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8047900643512085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3077457891267558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5195411557343295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6411381091697592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2857293326742982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.425277699788856, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6576857162271392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7073237946264732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9672451694043607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113028430467994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.428828338063985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.240415748286171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31732745689411646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4169107268215806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5751331640177964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.699971352318981, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 26
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9955
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8448713539086974, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.03601737314158593, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3326500751493593, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6348664713378791, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.61709586520727, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1850433506596399, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.341562534006733, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.10359955471313803, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.03937386823563904, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.251668035129171, enabled: true}
champion:
  fitness: 10
  generation: 26
  genome:
    id: 2692
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8047683314115104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0159416726435766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2700408031682655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7507907177919315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.658281398042144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40349255910497583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15129421176999752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6418346886271593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9986629290284377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1101885076303386, enabled: true}
history:
  - [0, 0.00017073906702832014, 1.7203351579230171e-06, 1.698750314212937e-05, 0, 38, 1, 6, 10, 0]
  - [1, 0.0011603337960200983, 1.3311699835774318e-05, 0.00011652494245335953, 0, 184, 1, 6, 10, 0]
  - [2, 0.1334023861372791, 0.001534643929932983, 0.013356052856953923, 0, 234, 1, 6, 10.01, 0.01]
  - [3, 0.4611585887199127, 0.006110057924840584, 0.047644579106079936, 0, 328, 1, 6, 10, 0]
  - [4, 0.4611585887199127, 0.004613611949899036, 0.0458845010299793, 0, 400, 1, 6, 10.02, 0.02]
  - [5, 0.7073491956619586, 0.018184728058877355, 0.10499505455688779, 0, 523, 1, 6, 10, 0]
  - [6, 0.7073491956619586, 0.009111629677174604, 0.07187961058055749, 0, 600, 1, 6, 10, 0]
  - [7, 5.462830919463056, 0.12463527051913129, 0.6883640790836341, 0, 714, 1, 6, 10.01, 0.01]
  - [8, 5.462830919463056, 0.056459459566041474, 0.5436660140892383, 0, 800, 1, 6, 10, 0]
  - [9, 5.462830919463056, 0.060741325063514935, 0.5458127089125688, 0, 900, 1, 6, 10, 0]
  - [10, 5.462830919463056, 0.05516733028670413, 0.5435131773589363, 0, 1000, 1, 6, 10, 0]
  - [11, 5.462830919463056, 0.06027020742189407, 0.5458423583078214, 0, 1100, 1, 6, 10, 0]
  - [12, 5.462830919463056, 0.06770719594676312, 0.557538681615113, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 6.238553585396507, 0.13465983735894865, 0.8277841519121182, 0, 1310, 1, 6, 10, 0]
  - [14, 6.238553585396507, 0.09012003272500137, 0.6745230756818819, 0, 1400, 1, 6, 10, 0]
  - [15, 6.238553585396507, 0.11000515259376142, 0.7092793605239684, 0, 1500, 1, 6, 10, 0]
  - [16, 6.238553585396507, 0.06649755480739074, 0.6209071552609509, 0, 1600, 2, 6, 10, 0]
  - [17, 6.238553585396507, 0.1282019106344224, 0.7655453252948273, 0, 1700, 1, 6, 10, 0]
  - [18, 6.238553585396507, 0.09733517889906952, 0.6583007909567828, 0, 1800, 1, 6, 10, 0]
  - [19, 9.504558584035573, 0.24148979623798472, 1.3167326794651135, 0, 1997, 1, 6, 10, 0]
  - [20, 9.504558584035573, 0.17408626027894447, 1.033364850372703, 0, 2000, 1, 6, 10, 0]
  - [21, 9.504558584035573, 0.1824687229892344, 1.0891698620478691, 0, 2100, 1, 6, 10, 0]
  - [22, 9.504558584035573, 0.21295641552727815, 1.1223364057334595, 0, 2200, 1, 6, 10, 0]
  - [23, 9.512768048536765, 0.32699140196739196, 1.4238260457786773, 0, 2363, 1, 6, 10, 0]
  - [24, 9.512768048536765, 0.24920411793277375, 1.0845888783297777, 0, 2400, 1, 6, 10, 0]
  - [25, 9.512768048536765, 0.4250460078370071, 1.557131272776801, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.5414737498866007, 1.765482098863836, 0, 2692, 1, 6, 10, 0]
  - [27, 10, 0.5967426136931135, 1.6829448024730795, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.5278721605814204, 1.4241739525229693, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.6541051917868045, 1.520382710381588, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.0711591328459642, 2.3473801501132807, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.2691354377796036, 2.6648022097791295, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.7691242297589116, 1.9487448376313048, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.8675342637841689, 2.0763756916623795, 0, 3300, 1, 6, 10.01, 0.01]
  - [34, 10, 1.1767591119883576, 2.2249660192063034, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 1.4309552008971045, 2.8597825583869816, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.8985457899146193, 2.2350123786265232, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 10, 0.6269254663069421, 1.7809449455181223, 0, 3700, 1, 6, 10, 0.03]
  - [38, 10, 0.981287658639118, 2.14052174239222, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 1.053436628533803, 2.1406658285421507, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.0759747991335873, 2.214923473831319, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.3696713778408738, 2.492782172023412, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.1056233949799892, 2.4340765256258377, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.996531969254297, 2.3213738929563346, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.1574954801174095, 2.5113816479208855, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.301538559722434, 2.613763435077927, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.2496166515955418, 2.6255299100033387, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.3567314988927632, 2.758158700463072, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.5427967245420389, 2.7570652333545977, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.4047939441802877, 2.721583025545064, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 1.3848120854182835, 2.7015288740078596, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.4412219653668068, 2.5245313060909416, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 1.0788050674123653, 2.206438233035062, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.3077185919486147, 2.210673198762998, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.590383717826996, 2.5622454068639766, 0, 5400, 1, 6, 10.01, 0.01]
  - [55, 10, 1.2255125088349752, 2.2797037250167778, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.52447396714399, 2.5982021903266763, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.555395761718073, 2.55065815320839, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.2963367067807794, 2.423221997924648, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 0.9116940970794544, 1.917365178834992, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.0041571195591763, 2.181948508577005, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 1.6607615103100457, 2.7332972811126015, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.881184834174628, 2.11100188362516, 0, 6200, 1, 6, 10.01, 0.01]
  - [63, 10, 1.0697898817548568, 1.8745998988370893, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 0.7769870840743769, 1.7765243533287027, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 1.2693662003669222, 2.0800255803465046, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 1.6896655657099788, 2.7683154720047987, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.5511476018865926, 2.8700991247297085, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.4754366289696068, 2.6281444702293917, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.4747461718575587, 2.5874601153175365, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.1629116366912777, 2.4186243180607394, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.1351825569162133, 2.2236351884169543, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.4096542037266326, 2.575880998176927, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 1.2185862634146707, 2.449747026301623, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.5648584000004246, 2.7456709231105862, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.0103647491724, 2.2202090611489833, 0, 7500, 1, 6, 10.01, 0.01]
  - [76, 10, 2.089044604642411, 3.192237593589752, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.3182009934207355, 2.6504972428861384, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.1447122826650364, 2.212962725599721, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.4314120782147575, 2.7232072879757414, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 2.0784401510307866, 3.069945489270356, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 2.1207218437173534, 3.2975159001534213, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 2.7847596313334178, 3.4642335961428494, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 1.9086041063389416, 2.994100800413484, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 2.1176123967089096, 2.9963058132051823, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 1.8670508489048288, 2.607086843808569, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.8541367725549147, 2.9486861433085347, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.2768029757025015, 3.338368468897922, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 2.753096792953001, 3.304516594387693, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 2.2362816823912763, 3.3719231269578076, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 2.278751748479506, 3.3746015657613815, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 2.5767079291396247, 3.47166123423349, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 2.7116964698448864, 3.6023042314237195, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.676591918285729, 3.4620989930132313, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.4826499120230703, 3.500203472821011, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 2.215978275588471, 3.37554008197625, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 2.2556923280854764, 3.1654685678173897, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 2.6081042659462357, 3.3896235092854483, 0, 9700, 2, 6, 10.01, 0.01]
  - [98, 10, 2.4634536528119937, 3.441502273573975, 0, 9800, 3, 6, 10, 0]
  - [99, 10, 1.888682438989611, 2.5202985963365245, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 8659a992dd019e5d
