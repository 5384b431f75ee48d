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

rng: 5434419544175742393 16137977405713716333 11564085358861880643 1264895337747185245 13102369751741325859 3318174715887131671 14223386059132403292 14240942027712277678 15789762067298367271 7588366325485266534 2248422978981852745 11862129052042044050 9993734312461125399 10377020178035749781 8862205889287192532 11755451463312672924 18155685678241389165 12958208569207603548 12024666243393507420 7946672527623234659 10858425253628627802 165836430794786468 5494193381457700187 10478497674579536659 6842659473442972338 14625890805309313523 13064109204891265743 8442242322388674974 17679258840015503247 3342639425196165418 15690887015040323775 15139656380286191140 1761445669773879185 16858391771666924686 6606983306421481471 18181819775538523873 2975313317049685136 7919896340041054514 8432037349477320127 6299748360812241015 11587243882859469873 12668520619327746239 2478201534612497001 8916301712714294747 12227619152339780914 9416880461359155638 1164531688456687315 2457451342045172332 2322259358558422356 17405680584875587870 8131914797845276683 11024250201892092822 18039604463566649837 4060012646510032676 10808876305149984248 1909708676325610347 13566553379185030674 17722069808208847024 7037958404124362778 7170159113572928313 17848080016335516295 216569603995018608 18241355955977167539 17094229403046760351 10871799962472447186 9319713180955810251 9016731509889760402 9638201714361827400 17279424968367629338 8610950110726260657 15744478623965040851 11663756095680108413 12898628133534409016 12996858690852318009 4559119992523607699 13515115230095573771 3605919442376098296 17480590966814783313 15494247598683778726 17587728564779456682 1374838372471301044 13938665867694498472 4017520522406041389 374954789514957668 5683106358449045984 9646296555836212985 10646410409224065304 2030952562478710571 16220759192789589172 7368277260812147288 13592479819762110331 1726508334921837347 3966999130536413205 1621011319714354631 3323868138265825561 1800100998843256436 7987187327200918164 7582135326942009135 3005893762186801954 17375750079148788604 5325811232661392230 6438734135278546886 11218934547232106332 3302165190372917727 10835345701694405550 9333560598254456269 7861261185994786329 16835986985010021718 3667711191597986987 13898117638740558325 5483739409630787500 18097857563894863517 6132482834081143237 10832570610545611916 16499095413683608587 18224357657052919656 12772882634592904344 12277966421014694501 17452352437117524521 8764995199544904019 11159342038641009833 18424817189356775616 17490013088935376371 2736308227559151679 5027973199006636693 8516586081872639073 1313500129116563709 2906519152667386634 16673121776087565297 4398965607554626016 1977262073130880054 3679248013843162088 18241951980195992912 9533099388590607935 17670952807568469613 13574424747309580034 2569928374174054227 7458544566836028241 14841345923572149774 10939542337269103590 2576666538587762007 9917294795645763744 3863125041640060640 5668650408190695094 10992542315271297801 5834225930710285119 15646518729964783450 6945486087795930973 6007383976834905212 16706002595683994061 1357344290561217268 14020386463276768332 2280559941401156188 842272055565897625 8685142586119585038 582295926801866927 11947269591860821965 17172167097029659672 15563421230871737165 18312912001278964482 10263979020056357067 10443256641888115193 11342857395017947242 8302198149510683792 632600588144544766 3597799000763787932 3735145123073006149 8452017298862669478 4125448083230668829 16427811591701380781 17662230211557552700 16235491711657935108 9203650160501873667 15675383803918430695 3327745486864851109 6372908397677691642 2168712345700222221 715394271964745781 16429250885754542818 13508293672057896388 2944106332637718037 12320411405776485812 3962235673684744768 4049471816937416132 9903363097593255071 9303019167456780727 1218097079530940626 5027112742630853235 7735502238699204367 4767257169330167568 14062747572415760864 3213678469975290874 16015108331502763030 8979251492748564554 13199514184909249406 8734311698098810159 10144448462459216657 7424585346094125950 3336195523035287577 1399786987924995886 9992725580182809621 11972597883793765628 13672720668155204515 16679951179763253881 14458960912702433766 17056532454213504356 11029709072475383459 1684681129218795068 10439666302506168378 13577033858254359935 5485695745352049474 6696759632891559188 17556253311489546004 10010451689662141680 3511216819918245725 9133578353637279338 14860540396273471301 6616501473362287921 3685639978190485112 8807376833210984195 4445549288956909966 2387670548756511959 6609629283594208434 6322591242125654792 18404462781947778130 15881724210080963453 5811427766578219741 15881543403759231027 17011976102245594893 9558865372865436524 9971431964933331736 18206433463641158072 8463702310993857020 13050943433464918707 8246184402329314703 2630790615089252997 7721989289662514163 13321922369628802603 17700573596792216832 16956651710204948485 2705007888432499284 16205594382395021643 1670519324165731382 15543584381322787242 1681282779519122652 16950576162489922823 12580110013506904961 11015329926512538988 12510804782226205740 1298124236500248248 12489999493739888022 3444132098102118751 6740548470706617328 680829991755619489 6543030947972255068 15150022921724940848 11382756287487846604 588960808636480509 6630929889770441339 2394898712466348949 2905951374644083488 3029715208537740173 14243406836805354020 1620741641552637238 15429100370961501200 16939599844377044717 15971131518321872354 7677472348269094984 16727208791726120033 6785228517090910525 10443571784508102090 1465081354726727355 4904294308283519368 10670168252330271603 9578569799330743423 13850816034606163849 14823712358231335027 2914130353185999804 12544972163184036909 14979209378456572455 3780905924003367382 6565399527720577651 12337456987088747245 3540838187323690199 11607593193644842974 8258062463766004028 17031133947117528344 13438313686420971819 883823142773498224 2935423545413106270 8210952536954810559 17745214960841754521 13848826218223673641 5811645800526252282 2093825368204708088 493115883600305383 16762249262954833334 1620358151339867779 17878243380926077657 13577941550982332331 11146660306240142655 8753838651585134673 8089557105746540529 11454824003065172152 16375832389730406207 14385209810460554375 5016456276332078769 11273511827261468881 4418782809875727783 9528389542345523234 6591943870036525020 16365395353996640154 224
next_genome_id: 10100
next_species_id: 21
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 9, 14], [4, 5, 4], [4, 6, 9], [4, 11, 18], [4, 13, 22], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23]]
  splits: [[0, 6, 10], [1, 5, 12], [1, 6, 7], [2, 6, 8], [3, 5, 9], [4, 5, 13], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4866146977007992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1308448892260627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45411331750210465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.433268549190082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2887838033270175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.344830481651418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1927859299737964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03262055325200497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3962437590798484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6662402674548804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4790493316822246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5346258893330047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.847935532882578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3111826415047907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9338316412190075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4289696196345152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1444902177984837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022580373108662122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.654688321064392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8286876491983185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.390243312991907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9691619828470721, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8052141212072104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0435309367917553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.435884699592528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2623145930364262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9934510937129917, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.684834571674445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31442111817527346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.63593564286918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18249278374636613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21566479001813876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0034704349060848, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.764977384245304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6495079217783406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.245125554519382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6950057846851276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.413334380502466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6455487139079226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2266582812931499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.842661831278777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8755330253517764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3984915043697326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8692328409886176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27266367130244795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9934510937129917, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.546720957712161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.990331254217621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4060291322936007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47882167032579837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.3163482268166815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2791621256063315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8489957965253864, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27396080224792985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5233168032086404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2330273642630791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.670075778754473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2381832587409445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5233168032086404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0537921760052984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4672200173317135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7525735106131366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8614489141070516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6814587118174092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.629628766917834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5186479887833573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.232842817608938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2291763238108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4674001117724877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2211752935456997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2492852703464217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2469517044496876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0461408261833787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2211752935456997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7543930148721274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1633758184246945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.914025684019476, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1486089074670611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5525843117514797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6495079217783406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6950057846851276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.666056905308187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8614489141070516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.864268287805082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5848953401347243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8839676527176166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.705499143849554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1486089074670611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7110495241578825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8176505525648734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45411331750210465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2554416848136327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6522532744211571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5712196512775649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7110495241578825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1654930608439922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6950057846851276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.561271351223974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.036818845960762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6704890127800074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4588070011250206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.864268287805082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7199452790566578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.646301794709934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0685844960916704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347952303992255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8227507819279024, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4588070011250206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0624102070262325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.867508815902426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9111828259473909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18249278374636613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48136240754125653, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.97292943614259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3106800414175521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3101453652439052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.4949322080084535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18249278374636613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48136240754125653, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5472744557209177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1889535990182973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.211588846759859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9838580891098048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5084174148999016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.008969700914942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5966683386634322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4332660059976801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3242468082982186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7642905128582631, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.831599093943662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4582011378380733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2880165991554442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1308448892260627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.885532389864896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5941352453737645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.783425829524086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4700902430885046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4508046027018189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1486089074670611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4599230072961018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8808040634301442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4588070011250206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.777609800973367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2309332173518672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.107171791199875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.026119273362976786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0895831636266218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.396669299519559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7110495241578825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0431670626921803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2657629290623453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02544433029110299, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4588070011250206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2248716990903867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8857561917369727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5811984174840737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5614092105268127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2570771681994604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11337380337687494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1198377975854497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.079415965667053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41152208099353293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8085880981826756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3254222980318561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.091555246845223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.867508815902426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9111828259473909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.618712999916495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21083705408999476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7570871941323936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0023303852049388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5118077632504687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861221210385274, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49672964507004846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8164108474914418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9111828259473909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.342336353276504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861221210385274, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4588070011250206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4582011378380733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5498007387318142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.4949322080084535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5472744557209177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.924199291734653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6028801360964504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3254222980318561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.390243312991907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47687690552693607, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5472744557209177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.079415965667053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.839735713357238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0753825971241646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09080588420809788, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.350882131643004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2841245509601285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2644194418985415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4788130417882424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7461133950972698, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2851745710016953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9815188815446274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8301645651415188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0269104939317075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6267658102799856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5908491784135386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1344257235949362, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5546350381695497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9815188815446274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1795881668646926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.211588846759859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8839676527176166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0015896987854985278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324054129416945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0753005434175815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.557957978116899, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.180758170682907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0461408261833787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1927663874598897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12265649328482281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8088904830720021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.689853482831354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.914025684019476, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2297698617645196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8734720076479686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17193025325672967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3254222980318561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1393475195078344, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022580373108662122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8612607095487774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1226001993915693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5472744557209177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.153088258889452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0461408261833787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1927663874598897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31907372852138294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.914025684019476, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.060340225006162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.867508815902426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7294298300095436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3106800414175521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5226386731868089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7409492975256222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7976036682486114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1308648794812757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861221210385274, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6843563137501876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2238152133356857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4300900645091046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7510872192948945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2291763238108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2880165991554442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.911445084444238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4335394807324622, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2686163152928371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.091555246845223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1308448892260627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733937553653956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21083705408999476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7976036682486114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.343038567398387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7228395744441576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.812263383180051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1927663874598897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41397052199002365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5062395082407041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7642905128582631, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.343038567398387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6866862438753336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.461054581539776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.118334147286217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8415548268808085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3242468082982186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7642905128582631, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.823637958627248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9353752286970534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2882775261875699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5926230743335501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7976036682486114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4961084359124042, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7777835303351066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2211752935456997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.083375215140342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1633758184246945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022580373108662122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.390243312991907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2504660903193394, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6121161779221564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5233168032086404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2384736068275104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.634118994173289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3111826415047907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23016011482533558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.276110490148175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.01625389139505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11679275919179274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8176505525648734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5958582930152073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7977478961235129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022580373108662122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.4949322080084535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6916827030591732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.390243312991907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23648330590743882, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1486089074670611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3142746168889117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692093393000873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5117552933474763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8164743919290554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9605632829092927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18907093489101956, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.09124784698227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5404474139334865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4332660059976801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27396080224792985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7228395744441576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0461408261833787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1927663874598897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020880867609224585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4064806645098853, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8614489141070516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172958802544982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27161032801217244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0269104939317075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8839676527176166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.945172250689263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3653515002808359, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1486089074670611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5873625351877294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4332660059976801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3242468082982186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7642905128582631, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4990621165296465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8939706952513076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8692328409886176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7324391071662584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6909955426928014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5333816969359773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9815188815446274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4700902430885046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3168919167823747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.0716092797358545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5908491784135386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1784075526037614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4677842385109754, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.091555246845223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7725449406987948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7147621230612367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35072547630463635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18249278374636613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6142818787152216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48136240754125653, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.021819637959964222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2291763238108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.071250290153102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3396873401246252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24257528036816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.135270596342528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4051669310330688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2880165991554442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11347807819399325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2065213423683194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27396080224792985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.091555246845223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.05669470181503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3106800414175521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0048241843088448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861221210385274, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.343038567398387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.156692932963857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9009361922755237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3017654649910058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3242468082982186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.091555246845223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9259505138752882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.975598749818299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3106800414175521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21083705408999476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7976036682486114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861221210385274, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5389110605226934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8906764200072756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5491287111783454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2384736068275104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4332660059976801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0293193262634155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.859971361783748, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4420706240703867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.025976562005667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0591416508924965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8176505525648734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45411331750210465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1168967931759277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.341678289054104, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.805643544954824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.340250016410696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6651833019185531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03235125841248737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4177880635131817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8324069606828519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5460010667942985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8096779232346565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1846031321435169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.9804204180130114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30522988251304173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24105961497144335, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5566445716055046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.146934635360922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.459815566027058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0269104939317075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4562028142878463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06882024025992489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3653515002808359, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13805068131980325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.001546151363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4012592482972017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9150308835371341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9505656664234812, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2953957858349865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5708472383084979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9607188661183435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5170241003682478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.848567358623457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.770987173791827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4715088086911665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.867508815902426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9111828259473909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4700902430885046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21083705408999476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.8279358909405286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9424688301310127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.861221210385274, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.864268287805082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3573383211278363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28936565741478837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2384736068275104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025752020591786107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9739707052046387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07344030719302724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5211907282497321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5739294497836755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0269104939317075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.561078805965515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.232842817608938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3653515002808359, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27396080224792985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0467665746746775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3907224642385447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1927663874598897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1071903563959496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.839735713357238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3254222980318561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.151569575809149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7214919018752504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27550219597363207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3774636261343212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6916827030591732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2734319473025152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5525843117514797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3602982366579894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0218364075985555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16425835983523024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.561271351223974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7159504807565454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5525843117514797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5314219019614614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1654930608439922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2211752935456997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10820599577482909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8192201835352354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4582011378380733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0305338618174376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.154812954978585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03235125841248737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.932745685030467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0985469932128737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.77400352094731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.70570649334255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.079415965667053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.498793786974974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1942534910351201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7378341076074386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.839735713357238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3254222980318561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7052130142674526, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5185030739893914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7862817792344932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07565621006447387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.682491486391387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19520257041920075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7028085717928317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.091555246845223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0938533897803957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.065575591290781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4486055021619513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4702660300167567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2291763238108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6080127723405275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030761882692412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3520580144907264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1486089074670611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.482184791930143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6987114509350083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33318376405880135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108386943475542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9823694802940397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3303843034353247, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1211501508270119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.842661831278777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.032288471242805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5397152346649965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5453112603955018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9803202554734718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8692328409886176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4454971228375125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.832976621062753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3824033858976209, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173828578218709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.278118667094183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.534078412865642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.933807456435064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2187343163195394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21083705408999476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9034252311237508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4672972363671324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8121906799647043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5740123654693248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1884975172080274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0744721336479746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19572475039964843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.966468334165164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759368829427716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4314552108326293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7831699835216033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5688774641738648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.144102051301127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.211588846759859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.945898829656258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5908491784135386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.773368946783873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5992952475517406, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2222216652039553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5921362838405924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7110495241578825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5658609486740906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.580117796088054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8176505525648734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03916794001177826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9872161944216822, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1126835051965585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6188201374169346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795198458710804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6899934408621213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.36388979111639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1633758184246945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1517524966141381, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8608225135201287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.653901625158942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7110495241578825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7718035010723467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5720115287011205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09290365986979543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8176505525648734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45411331750210465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4186713093911356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9380447404764993, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.661636953949309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7988119667475111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49667265569860874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8694878594389257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7913926665719344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7730879349347743, enabled: true}
species:
  - id: 0
    best_fitness: 2.7775901386654436
    last_improved: 67
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9983
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7500474495024478, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.782966652504519, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.251197431348929, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2473855289738325, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4345863799296594, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5480389474436933, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.8839676527176166, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9273236044523208, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.556240785650806, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3294052610153535, enabled: true}
  - id: 20
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10077]
    representative:
      id: 10077
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9606279780240371, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.471361603377037, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.13805068131980325, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.001546151363864, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4012592482972017, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9150308835371341, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.45875184599297625, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.1479713731230823, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9505656664234812, enabled: true}
champion:
  fitness: 2.7775901386654436
  generation: 67
  genome:
    id: 6729
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
history:
  - [0, 1.2678464158777715e-200, 2.116739798616919e-202, 0, 0, 74, 1, 6, 10, 0]
  - [1, 5.528799898047978e-138, 5.528799898047978e-140, 5.501086440834103e-139, 0, 101, 1, 6, 10, 0]
  - [2, 2.803461959579256e-56, 2.8034619595792558e-58, 2.7894094301876636e-57, 0, 239, 1, 6, 10, 0]
  - [3, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 300, 1, 6, 10, 0]
  - [4, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 400, 1, 6, 10, 0]
  - [5, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 500, 1, 6, 10, 0]
  - [6, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 600, 1, 6, 10, 0]
  - [7, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 700, 1, 6, 10, 0]
  - [8, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 800, 1, 6, 10, 0]
  - [9, 2.803461959579256e-56, 2.8034619595792558e-58, 2.789409430187662e-57, 0, 900, 2, 6, 10, 0]
  - [10, 7.621863845882562e-08, 7.621863845882562e-10, 7.583658773990304e-09, 0, 1042, 1, 6, 10, 0]
  - [11, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1100, 2, 6, 10, 0]
  - [12, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1200, 2, 6, 10, 0]
  - [13, 7.621863845882562e-08, 7.621863845883617e-10, 7.58365877399029e-09, 0, 1300, 1, 6, 10, 0]
  - [14, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1400, 2, 6, 10, 0]
  - [15, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1500, 1, 6, 10.01, 0.01]
  - [16, 7.621863845882562e-08, 7.621863845882562e-10, 7.58365877399031e-09, 0, 1600, 2, 6, 10.06, 0.08]
  - [17, 0.025783247192200254, 0.00025783323410838715, 0.0025654006278139777, 0, 1730, 1, 6, 10, 0]
  - [18, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 1800, 1, 6, 10, 0]
  - [19, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 1900, 2, 6, 10, 0]
  - [20, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2000, 2, 6, 10, 0]
  - [21, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2100, 1, 6, 10.01, 0.01]
  - [22, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2200, 1, 6, 10, 0]
  - [23, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2300, 2, 6, 10.01, 0.01]
  - [24, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2400, 1, 6, 10, 0]
  - [25, 0.025783247192200254, 0.00025783275575331306, 0.0025654006758808095, 0, 2500, 2, 6, 10, 0]
  - [26, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2600, 2, 6, 10, 0]
  - [27, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2700, 1, 6, 10, 0]
  - [28, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2800, 2, 6, 10, 0]
  - [29, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 2900, 2, 6, 10, 0]
  - [30, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3000, 2, 6, 10, 0]
  - [31, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3100, 3, 6, 10, 0]
  - [32, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3200, 1, 6, 10, 0]
  - [33, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3300, 1, 6, 10, 0]
  - [34, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3400, 1, 6, 10, 0]
  - [35, 0.025783247192200254, 0.00025783247192200256, 0.002565400704405388, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 1.5216870673997651, 0.015474703145919652, 0.15140177222153128, 0, 3667, 1, 6, 9.98, 0.01]
  - [37, 1.5216870673997651, 0.030508689701823997, 0.21302678751764034, 0, 3700, 1, 6, 10, 0]
  - [38, 1.5216870673997651, 0.01571379396446688, 0.1514367368435428, 0, 3800, 1, 6, 10, 0]
  - [39, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 3900, 1, 6, 10, 0]
  - [40, 1.5216870673997651, 0.015342488419425496, 0.15139848526921718, 0, 4000, 1, 6, 10, 0]
  - [41, 1.5216870673997651, 0.015216874871788064, 0.15140595110515004, 0, 4100, 1, 6, 10, 0]
  - [42, 1.5216870673997651, 0.023148266709288805, 0.17002993079490886, 0, 4200, 1, 6, 10, 0]
  - [43, 1.5216870673997651, 0.017047687331236135, 0.1523150700363447, 0, 4300, 2, 6, 10, 0]
  - [44, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 4400, 1, 6, 10, 0]
  - [45, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 4500, 1, 6, 10, 0]
  - [46, 1.5216870673997651, 0.016455376058357563, 0.15175963227115047, 0, 4600, 2, 6, 10.02, 0.02]
  - [47, 1.5216870673997651, 0.015218578065034117, 0.15140578088076337, 0, 4700, 1, 6, 10, 0]
  - [48, 1.5216870673997651, 0.027325002154983725, 0.1925340083315974, 0, 4800, 2, 6, 10, 0]
  - [49, 1.5216870673997651, 0.015610370406071572, 0.151417026290363, 0, 4900, 1, 6, 10, 0]
  - [50, 1.5216870673997651, 0.023475450710413827, 0.17153591721249975, 0, 5000, 1, 6, 10, 0]
  - [51, 1.5216870673997651, 0.015216870673997707, 0.1514059515270374, 0, 5100, 1, 6, 10, 0]
  - [52, 1.5216870673997651, 0.015216870724597384, 0.15140595152195246, 0, 5200, 1, 6, 10, 0]
  - [53, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 5300, 1, 6, 10, 0]
  - [54, 1.5216870673997651, 0.015216870673997651, 0.1514059515270374, 0, 5400, 1, 6, 10, 0]
  - [55, 1.5216870673997651, 0.015216870675019797, 0.15140595152693606, 0, 5500, 1, 6, 10, 0]
  - [56, 1.5216870673997651, 0.015217491110731816, 0.15140588929006207, 0, 5600, 1, 6, 10, 0]
  - [57, 1.5216870673997651, 0.015217223191773245, 0.151405916118485, 0, 5700, 1, 6, 10, 0]
  - [58, 1.5216870673997651, 0.015217648894649733, 0.1514058735109009, 0, 5800, 1, 6, 10, 0]
  - [59, 1.5216870673997651, 0.026599916858713504, 0.1881625195897524, 0, 5900, 1, 6, 10, 0]
  - [60, 1.5216870673997651, 0.015216870674268775, 0.15140595152701078, 0, 6000, 1, 6, 10.01, 0.01]
  - [61, 1.5216870673997651, 0.01536857987779092, 0.1513982077058235, 0, 6100, 1, 6, 10, 0]
  - [62, 1.5714453139360591, 0.03093132421330244, 0.21654785207949934, 0, 6240, 2, 6, 10, 0]
  - [63, 1.5714453139360591, 0.01571533274119566, 0.15635674638036026, 0, 6300, 2, 6, 10, 0]
  - [64, 1.5714453139360591, 0.015714453139360592, 0.15635683454664512, 0, 6400, 1, 6, 10, 0]
  - [65, 1.5714453139360591, 0.01581033845130938, 0.15634948222745973, 0, 6500, 1, 6, 10, 0]
  - [66, 1.5714453139360591, 0.015714453139527015, 0.15635683454662866, 0, 6600, 1, 6, 10, 0]
  - [67, 2.7775901386654436, 0.0458411186635144, 0.3162502202578723, 0, 6729, 1, 6, 10, 0]
  - [68, 2.7775901386654436, 0.027775922707219215, 0.276366727197619, 0, 6800, 1, 6, 10.01, 0.01]
  - [69, 2.7775901386654436, 0.027775928028631876, 0.27636672666279966, 0, 6900, 1, 6, 10, 0]
  - [70, 2.7775901386654436, 0.03910431232595312, 0.29272943576505545, 0, 7000, 1, 6, 10, 0]
  - [71, 2.7775901386654436, 0.030490494908519374, 0.277411783083659, 0, 7100, 1, 6, 10, 0]
  - [72, 2.7775901386654436, 0.028321629857856922, 0.27635644833535844, 0, 7200, 1, 6, 10, 0]
  - [73, 2.7775901386654436, 0.02777616532427718, 0.2763667028260827, 0, 7300, 1, 6, 10, 0]
  - [74, 2.7775901386654436, 0.03902282039812097, 0.29513105228901393, 0, 7400, 1, 6, 10, 0]
  - [75, 2.7775901386654436, 0.03516173505515449, 0.2852520995089966, 0, 7500, 1, 6, 10, 0]
  - [76, 2.7775901386654436, 0.027775901387798778, 0.27636672934022016, 0, 7600, 1, 6, 10, 0]
  - [77, 2.7775901386654436, 0.02797977928744214, 0.27635358621687905, 0, 7700, 2, 6, 10, 0]
  - [78, 2.7775901386654436, 0.035436431466976025, 0.28096804416646703, 0, 7800, 1, 6, 10, 0]
  - [79, 2.7775901386654436, 0.027885547683925788, 0.2763578626420561, 0, 7900, 2, 6, 10, 0]
  - [80, 2.7775901386654436, 0.027888167310582034, 0.2763577026131431, 0, 8000, 1, 6, 10, 0]
  - [81, 2.7775901386654436, 0.027775901437254166, 0.27636672933524936, 0, 8100, 1, 6, 10, 0]
  - [82, 2.7775901386654436, 0.07419315432892169, 0.4193539244652968, 0, 8200, 1, 6, 10, 0]
  - [83, 2.7775901386654436, 0.03073631692758079, 0.27763599536784045, 0, 8300, 1, 6, 10, 0]
  - [84, 2.7775901386654436, 0.02777592296665092, 0.2763667271715446, 0, 8400, 1, 6, 10, 0]
  - [85, 2.7775901386654436, 0.027776610330087496, 0.2763666581625686, 0, 8500, 1, 6, 10, 0]
  - [86, 2.7775901386654436, 0.041278884826509606, 0.3059702500413295, 0, 8600, 1, 6, 10.01, 0.01]
  - [87, 2.7775901386654436, 0.04057415989540712, 0.30284688435616886, 0, 8700, 2, 6, 10, 0]
  - [88, 2.7775901386654436, 0.04127574951264292, 0.30605713874135665, 0, 8800, 2, 6, 10, 0]
  - [89, 2.7775901386654436, 0.02777810519580012, 0.2763665085563891, 0, 8900, 1, 6, 10, 0]
  - [90, 2.7775901386654436, 0.02777979393582082, 0.2763663408358742, 0, 9000, 1, 6, 10, 0]
  - [91, 2.7775901386654436, 0.027775901880934036, 0.2763667292906575, 0, 9100, 2, 6, 10, 0]
  - [92, 2.7775901386654436, 0.02778054155574765, 0.2763662649365702, 0, 9200, 1, 6, 10, 0]
  - [93, 2.7775901386654436, 0.02820352049426774, 0.27635560067393955, 0, 9300, 2, 6, 10, 0]
  - [94, 2.7775901386654436, 0.03078051528209578, 0.2776109660640134, 0, 9400, 1, 6, 10, 0]
  - [95, 2.7775901386654436, 0.03813582762499208, 0.2882604192752939, 0, 9500, 1, 6, 10, 0]
  - [96, 2.7775901386654436, 0.028654565154409055, 0.2763754042726316, 0, 9600, 1, 6, 10, 0]
  - [97, 2.7775901386654436, 0.0467657200868395, 0.29924610244827105, 0, 9700, 1, 6, 10, 0]
  - [98, 2.7775901386654436, 0.0331947235393917, 0.27797126478359035, 0, 9800, 1, 6, 10, 0]
  - [99, 2.7775901386654436, 0.027776595298435406, 0.2763666596630165, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 481f8f486c52ad6d
