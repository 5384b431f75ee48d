taugait_checkpoint: 1
generation: 100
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

rng: 11621005621394323809 10645976560894463420 3916234423731339693 14745005087846138323 1410050449355703730 17366872606579584987 14090683612525252559 5960362505762575072 9736213977744825031 1575920576989712786 7712530555534589098 10879913675702699257 273854504797857591 2198330870991790140 17862566896079765396 16314754651763490117 16838693223556402253 1914836825878449111 11400222103953906089 4359323948829723408 6770768565391094609 11310665207006642956 4233283337677256326 13393578641602753733 3109035819095610130 7415006624270704138 6889644914104990454 17611361971992626918 15360441127619962872 1872669198292682167 3106200093463807469 2943799862163143252 9132425414353884313 5356838153810849914 16932131363559447706 3317767283582224479 16214018381460455447 16701377594513062505 8828590433060481125 701844130536750966 7909271081339372450 9091085700185697831 3595052898521249382 10805378952028616409 12938274874372161165 4984763524839485629 9542431107819687440 769666855859915259 17444237019574689519 1325972551855606840 5424523420072864437 8006745087322451314 12127950032241984112 10868013615198182797 8270762691220366358 11248923608076390146 13708469229309919887 18331675966583982429 9944576255245351474 9601144651883846050 18402474277853197780 3516803440724224349 3455665792923880148 8828376199461700234 2745969054202348698 13351158970197991917 2484975057498477433 11582621069775122706 3564758389161336118 183654970818684393 9199896093876022202 7937464187019119993 11699006402720641988 12165215931795675084 12195054120584663978 11435608141396532786 17607519877579601610 10984241012546723868 13650696623503631873 198411627077018759 5993680033448352319 9652954504859375324 5070010289256545310 18224832381324671828 2149356552863760977 2149621024794994378 12478086922316561183 10926814769031238026 16421729081871516800 9961396264754184814 1824650707981697432 4345000664444482563 9812621746711366438 2820770417709210057 807997493773033612 5022626676327046325 11384470784007893829 5978682580369257853 14053958619728738275 4907225299424918266 6786218204842649256 2404439763398859152 3908788822502237742 6062084891878979720 7410831752949453792 13288916722893839570 6491698240322193198 13731395639606917000 3513251009545908232 11509693361144550730 16159198953054577006 13800782197776157 13189039509567406160 1629189758549417043 11188336523869800900 15617762297600314147 17058310608025102463 3742309261386581135 5966049465570438666 4091190967537779161 2011908896390844617 794898408993979615 17321272197375745055 7471299633791336069 1472031193056003879 1608076794357636022 8219145719557159177 13391192796608938318 18118140871480529468 5918416460015779043 4247326585374302349 2925740191619281223 14805950641622003546 3469337433901029405 5662643893394750355 6237200763626360543 2693967775974934732 2223321755161977138 7961705523009378206 4807506413170485091 8514380282703205208 6374779647407956737 17004584076448495898 3774287769156972802 17901111221356520459 13481571990717464497 673910283856653299 3417528404556214119 11599365235695116411 11001762753434186309 230540605785571386 321599807972352668 10650476302676541453 7755463707657590663 15833080874241645976 3618483807705208396 4725224165352396438 932156779801349182 10759884197863342370 18437149348888748394 8866185933798455775 743820633316708739 12671299447040941158 9932153650520393284 23563248912669290 1783045699682605555 16540896576594823830 12225007669521382682 10639470026878742094 2629383836924818362 2719693765234231255 12786899627877151603 9455537340849994692 17793335264276228513 4539040337995431112 15567175505431437847 2987222236655806161 6305780259667776654 6059560685879503528 69801362999694225 7425324013775802273 14589939986837749770 18031872605833832464 7150837449039023849 16147346098528040548 7849741571145612777 14728248590953280929 4705090012836079024 10811270389071344542 17333786390254236513 4547573518810470004 3548050287852441983 3096595060087217211 12012821198929849365 10297603084281757368 12132736859120261876 17363913453966621755 296470712814146112 2468211463089666529 13478099202640501587 13909511210787890926 9520635061993130157 8520680562169418307 5250147281709726772 18195638944354833979 2501039497582783335 3106711219966261237 5688371255707092110 15549854375373217248 15624920668399551677 3715801670731256855 2385680641697809841 16832743012294947058 7322041391184803586 11834869643332444402 6179713106829409121 6613530537898762389 9809209147589928003 10837643057107364432 14084135249838313656 883071142004818053 5059292455178842742 16266252298246793932 10526353620233446251 1774375198581638321 5405202298072152767 9042573278147194095 15326426029474468310 13664584512641007804 13017749917225689389 7186850032542110411 16324069226949051355 15913940911736676281 13832409355844733647 6800371389357827626 4306370859554463336 13394572672256115178 12603669686490198149 358691308434039588 9055061230709892857 4408710218501312614 14229449365797981841 4105897806124849217 10603819296193136622 11374982990882148700 9729046947240810985 8126291758527963850 13376962435396880331 4074265326617964788 13505701034373452266 11723387420461116783 17600110140922252482 3729252801245220469 11209394846605192865 3944033275535547241 13441804577453798734 2209113348886281674 9073693377233612813 461172220514673631 7377089508331550674 8102142992956594842 285974632246258694 14269440480442219720 14181248964739439778 12639307805674407306 16710609259033101996 18309707251650917215 600530138119006370 13567938834229603571 13152089064530893203 6517729024991567933 2919967276763631475 10236474239464393055 11786626560965784086 17759711357678799726 6813420410980919319 13107537849644963760 9444192515079800244 5239016205258717802 15041428850994479904 10173518532077856087 13571532358992140638 8184096500749910129 7824767854689174332 11571089750968006740 18275348294735962417 7235630773423066476 14750671051919684232 9698480911850917606 9812632795752681264 11992819356952651943 2606922904894840862 13796956237044171075 2081302208204698717 14501233769340504094 1346926227944269491 14680061314701486360 9510635625111224241 5529235791351389414 7403314747777235219 6350886813988875844 6243207795579624634 17722329324796066956 1633380678346736281 7421799678703142883 3440833569236449875 8475974164576725344 925533824413307869 13574059482771374401 518627355515601228 4250134394881389409 18027354934531379989 257
next_genome_id: 10100
next_species_id: 171
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 13, 28], [9, 8, 21], [10, 7, 23], [11, 6, 25], [12, 7, 27], [13, 7, 29]]
  splits: [[1, 7, 12], [2, 7, 10], [3, 8, 9], [4, 6, 11], [4, 7, 13]]
genomes:
  - id: 10000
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2875511233099398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7415230413107305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02205779991858478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10001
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0007626818246305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13608083399293747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.948601960987153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3375411679873405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1953139947438007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17075769139889108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6468893929021111, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6586020732284883, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7179391267062036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752988495499478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4089828647859912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4209436733002978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13617223496794328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7650584639354236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8774540506230267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02024150315848383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.775886444251073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5506136003893886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1748120489583428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8757560032347894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.152667891989895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7398852880705484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11081001770811338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9377717277325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4899309671106082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1019414141362183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.28619909876956806, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9211792486000511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09889426567086301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6275641213601941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5389978997506462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.368880876919068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17823381563459972, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4896481440196465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8377761076144989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8913699012047405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3571486900604306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0027443655754649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1975946951642205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5114456184195704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8119701458051232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0357565400560511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6026204028780544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3199923219720342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7727889934871919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02024150315848383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1836121580077525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5506136003893886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5788994778417943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9585842229398656, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9845826070674955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05844092556556024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42235473705157905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3068959834639815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.275575230948316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9073761121945252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1231860183471831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6292964176793314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.161556921157559, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5007386484975331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8398690079861916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8507445249692096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7053071942494779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7710647077769051, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.076609469376451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7554514782328363, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.639312258798858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5625154884334975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10907618844467293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3596009203013364, enabled: true}
  - id: 10008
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
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5895198079321653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17983402923127978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9377717277325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3375947702560784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.950449476041544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7315431260326366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8955505191600026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28170044408674233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9934941550957751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8268878504786671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1682217526562424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4938917253510435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7593095191935391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7552395874186288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.299760629273232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4787977071036988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9574603674961921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1077610390448624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16332562464773456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.306960619954442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3563878126967126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9426507656912106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.368880876919068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20579977063017846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045864610389127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28062841735131727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007792140549366236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.009112028641065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6292964176793314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7270124944554235, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2616262748014089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7398852880705484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33013533033469056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.441334780430662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.838564694213733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4899309671106082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4676111035945678, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08145824567709359, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7946394283214329, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4433991206519516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.453785701945243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3826969322252772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07557885625840188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18820954691530956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.534917013745712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5544689085859509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2862277442574254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9949257468689323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.306960619954442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1494717404201955, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.368880876919068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2127361973717383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3523542947959326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.569551269162931, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.076609469376451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23266030599642118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9057956371160634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.738147809872024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.473569354029444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0027443655754649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3917449944604774, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2098818267324647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8398690079861916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3415683890261563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6337488996654943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5886571456141642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.076609469376451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9057956371160634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5551118483092914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10907618844467293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3596009203013364, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21421619841952944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32067045098645863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13433938960871117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007792140549366236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.076609469376451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9117766499561915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9341852154442711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3563878126967126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.368880876919068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5807607587285132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045864610389127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007792140549366236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.009112028641065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2326526415573701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5613473508275909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6028216491209621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.415021155888632, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48639761273077303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3690426166762701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1399187243965871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.223736926620779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4835261893405856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.121804147617016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4932498584721206, enabled: true}
  - id: 10018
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9657049587662205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18572227236723138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.799289632129032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5575821040930531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9266190878295724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5177713436415841, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7448165655138896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.414496551321116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7733096519509, enabled: true}
  - id: 10019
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6294774530071866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3214528896546733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6442434858905814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6734403169087482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5120671986759942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7808616301298268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21572290637644354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.484353742845065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7297326669376578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0351759881219826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.334553463005621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7384547613144301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5774966408756972, enabled: true}
  - id: 10020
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.835669770809876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1439258782080675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2714235087194274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3358286660732663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7808616301298268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.83495317230632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02024150315848383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1919935289235113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.701638518050356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7817502071139735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33013533033469056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4089828647859912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7721196685676381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.866818483229862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.701638518050356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47205574116137794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7380220053095448, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2330232337757556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0381504894271165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7398852880705484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32644049073458736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3877296276996063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13410590283135676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2689837213112858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4937305058353656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3702491887412767, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.65546340448299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4433991206519516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0988893929404, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.253151370398422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.276726292971269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2656408536928156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.484329039289402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21668791847216975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6586020732284883, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0381504894271165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2890387562908106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7611088707318907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.254713405966981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4806398999559789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2658344193271498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01409270855693201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13617223496794328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4937305058353656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02024150315848383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9362759719861589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4736250613644167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.372542943278768, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4728167164043045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10025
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.276726292971269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.019527972019979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6214544710507729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2474000059530093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20041213944369834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4916874098112003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0958144240036827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8856583098901318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5261485640807795, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06693390003546384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05844092556556024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3056763192058614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.055825108320990136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6934496936901208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.018971567205406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24559364945367745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9765194998118607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4049603855304165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8559385052090229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.038730476840471484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8268878504786671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.311397269490276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.276726292971269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7007175974982159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5605899430886212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.299760629273232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4787977071036988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.710756475162856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.19192263133252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1597115692936313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3053127514681422, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6586020732284883, enabled: true}
  - id: 10028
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07557885625840188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4938917253510435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7007175974982159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3375947702560784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6157117900797058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.299760629273232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3074219399768888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4787977071036988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9574603674961921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8955505191600026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16332562464773456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27695931098872406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0752988495499478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4089828647859912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6026204028780544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.073253709741868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13617223496794328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37198328062497277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6347276941232953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.701638518050356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5506136003893886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36968771043609083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5051005254637243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9499862671645474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7398852880705484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33013533033469056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4827572308025146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1141670485803965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029942582049317323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4433991206519516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3010413728170118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44739052563975157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2492913175848848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.076492205371714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34494656771768195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19391822881196777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48639761273077303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8056610026271778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8246432351919571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2475968085497422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2333539713173794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8194457109458455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8964530608600022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6118990871288041, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7622645868598301, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48639761273077303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6656655348461604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3948498914445271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0469115735059813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6352315441515802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1483528669587555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9178388597669134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27847533490313986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3178224046757323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1457946816463407, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3826969322252772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164566265963327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07557885625840188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10756270970282777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4089828647859912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.004259565722691039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13617223496794328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1155165834136778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.242678353945439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.731085676156421, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5506136003893886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6789931003403575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6008255787000936, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4078938832700683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4442952471580583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29229083025086533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9845826070674955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8334871628802398, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9252168782838226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.21367991810422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6618856377893847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.009112028641065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4938726364029632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0754763698428638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.037325335440105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1064592895202097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1908302681840861, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5009466239405167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2184804947262433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9057956371160634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10907618844467293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871116129672191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898824754194669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8344883759576653, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3826969322252772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5688464420811408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04139744351058838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5120671986759942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5125768196672887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9549887195621523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7808616301298268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9933659540665174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9015985185375388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.242678353945439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.483608843238609, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6789931003403575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3322517197627306, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8067400098059606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22312319154168436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5125768196672887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9377717277325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.099962511092858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7093182725027622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7239678225453668, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2910255016531606, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0958144240036827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.306960619954442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3214528896546733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1439258782080675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.564053091628065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.367969433793269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6934496936901208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.751127937288649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8211827867330577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7817502071139735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41585836891921385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5774966408756972, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.06791747264616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.368880876919068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4565901878665946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1660065197680582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.147970155420906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.838564694213733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4899309671106082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4626945519650767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.28981592005054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8377761076144989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6275641213601941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7499393657027471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2867046432664675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0130054704618607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3258075606936472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4938917253510435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6307301160839989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.02624887119184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.299760629273232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0103915722187358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4787977071036988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1549491839782862, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16332562464773456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.131259823463128, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33004303936034596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9426507656912106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9845826070674955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1204681728212715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7866543689173982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.777718201169218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.009112028641065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5823848426856977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1661249499645814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9794896981869408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.344072627817297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6407025157084499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9377717277325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8892535466677254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5184624267174528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8688910162245539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9518001618327131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2723081177984604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06278029186462453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11694311521034184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.276726292971269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33013533033469056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9738951726761705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8826565281332556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8166249787146358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5510887604938295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7745705761670933, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3563878126967126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6602446862376792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4470981140265864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9845826070674955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045864610389127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7886454148084974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8910863584455737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007792140549366236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11015113404719494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.009112028641065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06874451315977226, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31302097792481626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.784847949732129, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2098818267324647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07557885625840188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9016004139273317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0794004797312606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18036318805408447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.170914584103543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44466436603859516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0940961185720255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841315976548539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.076609469376451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4622377530831644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.673595698786448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2679221397446754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6789931003403575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3596009203013364, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48639761273077303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8163619096958183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8916118740629168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7007175974982159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7440507583602813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2117190491042096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9574603674961921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.498946640897455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5500018784522863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7495490734584502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6023464422883672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48639761273077303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.223736926620779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6293216050057837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27847533490313986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6677886400976665, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1168752630240315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.508962986861859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19557867579002952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08516462774973399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7007175974982159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4963481566223296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5544689085859509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6934496936901208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8095431064521277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8707215909173129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6031723207718738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6789931003403575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29196506879268475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281767110959101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16567756931686395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.164442424652316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9377717277325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1985632425607817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09455248725307042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4063053482150967, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.484329039289402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.306960619954442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2743516767778674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.659744717752517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28983495463949605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7034144033804832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1091428760419286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1782700378719895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4626705823260964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.146069643413623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.484329039289402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6586020732284883, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2098818267324647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1973825935140017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5198966800280735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7196232474178061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2831645976101909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.604755780972321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2639450393052662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9057956371160634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1841464734283489, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8566116566924645, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3596009203013364, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0699149592002795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270654551807282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.368880876919068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3637860615582644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6583213638372512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6708534868203002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.733174512049405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1508443951026546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1743288752105905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.484329039289402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3654112307343106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6586020732284883, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.381325693402646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17918891192388886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2178168478299956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6706337885250306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0860356857642475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.297112835571168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4577793923086153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453102830117114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7430072060201335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45022972868033795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26296269994071064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5168321085818157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10055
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12207843331734203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1439258782080675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5120671986759942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16993801089481209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2883200386525233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6339912419089626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6726106766435374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.017523918375701775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5506136003893886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6898114471398213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9300948954082378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8398690079861916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05844092556556024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4963481566223296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9200816929978327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.076609469376451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7585984670390595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9057956371160634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.123601272254934, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1070245744530554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7720902126693667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8423471363401844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33013533033469056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668346487741152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6265727721117568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.838564694213733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4899309671106082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12989065676532213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08899959758720244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1862018560908698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02091981553812458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1438610642468137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5904435201957781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0955080216539235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2819836157677062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6275641213601941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1556190839283085, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3214528896546733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7977849157124823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5120671986759942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7808616301298268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0413052646819034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20815437292923078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.395241879806594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.322170280041729, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3101143339139383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9570297831668912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.414496551321116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5774966408756972, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0924358281853306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27230273932494864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05844092556556024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.259173791417529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5200515996242229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6934496936901208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2226551023644356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02024150315848383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2387542864185819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01797220662893856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6178218701839122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10060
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6938451102512366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.580703476945265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0293129801935326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3067517463094855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9851822456606399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7129408828954094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9480576810161574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2177622550123801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5459044966420499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9358733208829595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9715722934115805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.484329039289402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5597550467145653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6586020732284883, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3107432666958063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.981000519284859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49008028359439737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.268706622280842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5704942935161395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9845826070674955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7366269307815896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5656040419287548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09995447300553761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6174368207120771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2365982533191358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.223736926620779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6292964176793314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3838419829229729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8097531108562848, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0123356302692592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3277488600059755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.344617292371638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9226225124956411, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.580988401308227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08485378823526335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13617223496794328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4409325797326384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4826093602345778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5748309675459083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2200832541926507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.701638518050356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5506136003893886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4337435618555745, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5451482285811291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3391074320772853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07557885625840188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.170247255177536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8200875144197537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8181906170426928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0049380583159238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.02624887119184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2013739049088896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139430195358408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4787977071036988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9043117451381593, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.518930393293123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16332562464773456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6122551266615307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3214528896546733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6546143076703416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7036425204359529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22088354146109512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5977531646966687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.223736926620779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.511139438142812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8294159506330514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1565145228803617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4422400434627819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5029340441005266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5565886059945802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4801262283967087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.832141280434328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0005802220452225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6408427247293407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5432544767417722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8653219988868821, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5085281542131548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1864281618178697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 10066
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.388612688871095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9883907592423853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0828915438692728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323346442483078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9134989571832544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36768761286482254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3375947702560784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4937305058353656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7932704323148444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18370905481025673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5261719315181184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9930997390102242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32621039860707235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9792068516314048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0988893929404, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.920708294112532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9705679531147031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44669990856762665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6527492262906293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5898748578246684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5840680373510745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2276064891134764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2232967542836, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.815822208395274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8790531099786123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4968008857902391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2794493128446112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25797388460419074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09575900240973922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16730676998831967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5840680373510745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.992445064693883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04687601043625589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0865532074047832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23911160940347537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6038207969600824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43960929732182463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27359367346856955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1261576659757224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.042936716036700184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7059894285938615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6123639745913425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1946720067033088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.669721571829452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6294955395796924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0608776693286734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9979356517591298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9001966795061633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.768600468058658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.855778598428208, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.409380523080499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0747345179046512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3287518652642607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20766348028579912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4895418182709865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5652978024514366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17190103612875396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8363075394905537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.094019231655934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04797001917469185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.703782624582541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25687926916437154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.430821763700885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29191853849936267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0128320571928964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44473093098643357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6954016170024658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.624660856091632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04687601043625589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6294955395796924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8028124730161097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9632634437013091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.409380523080499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2616147342511307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7805145481519519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5534309544027932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6477664373743106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0693697105399233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7328465681254337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7915743274418974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1666866002997507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7958790013337209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3759291911219287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13432240833957781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5380843120599397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5698560124827887, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04687601043625589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.53896202233728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.054275885363583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6294955395796924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22588039430261564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7674485786823197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16762526380148923, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.409380523080499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6936653629501834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7805145481519519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5480220010157432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.737476148477832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6665045621240204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.436507565075629, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.430362156301313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.805542306652561, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2897478155113567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3201265235719066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9282232751323132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4848733487638692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0986668829578479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.894883221519926, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.233601142268324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.363050529145748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5374221063941798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.668209726923412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0752746393836472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.249914062318429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9747885428867722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.918847811405362, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9623124151555704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.727282129951366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33776454666448585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.385490392226601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5368038892425613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44295970700578824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11604909127993424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.851531348452037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12495530955654499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.187279768677519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.834199299708153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.782344292912755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5840680373510745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7395856818214477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0924221043333409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.029613861670071, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5125016467435053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04303006542386997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1370672460118188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6477664373743106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9341024555213331, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4157447456277165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0986668829578479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14442488369031306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.000489909226874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6878192163735966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7287427033958064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4788553468397723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008983102051485503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.2868615067621905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.60267499756634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8790531099786123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19207729912898353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8941805273085996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.68441028250444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10618264874145533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1409420337588585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.606152687291172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0986668829578479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2612903612778674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12404854852805602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.048665756697567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6532249498562162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2686153149049935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687840021400656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.249063803216377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.195019374128903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2500203743617421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6204911019853904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9029226841515062, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2545221800825472, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.462188255327172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7365414328486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5997220689893816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.812113453721527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4925796013677073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3592339953765853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6294955395796924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6002345066532789, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40500046573332815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.409380523080499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09786452641407761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4947674119713361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4140749374939547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.618511269678485, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.585907793877287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.60267499756634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8790531099786123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5118072620422482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31346508986300853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5840680373510745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.610946768647427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3418537610928147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1953215841573748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2232967542836, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20646928808004827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.942293899675567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.87212860486124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7700533399955864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2212480848425344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4251151207329297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31021526075988304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9638890974177917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0986668829578479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04687601043625589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.339346016563271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.7990846137870795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05700824691110623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10634506716882414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39916922313826003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5001142927043953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45187673456185407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4156181182268052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5380309125435578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7290153275203664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47794871318630344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.952700194307462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6012320714969426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0986668829578479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2522905437402043, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39036677249932883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0864949244096878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.597771441259317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6477664373743106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.437570520971933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.247407209138314, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7751651389673075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06205446995524082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8752081324931154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037048436349622516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9509208016615895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33429870921138916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013453538921784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.409380523080499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31042873291402295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9945751624749457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.657227776087798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5368038892425613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8019318207149759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.409380523080499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5150361388860634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3398290781726878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7805145481519519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5368038892425613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5161783698258842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8106049470747474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1460512748929449, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9876308553029829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060550933744049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7914963307118286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.473796194838289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39431994395097414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.203890574147846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.859309572271166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5368038892425613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39632021519507366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24443617792745898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.906905816055054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8055242289307225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8357402690401827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1533520729884692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4231060474439325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28644096410441033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.574729913901989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1783449334301648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.849617727894141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6819354896317009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5930816493572908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.044871004140261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6294955395796924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0919783736782182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5691762007370852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.003194669443650433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5790898100232367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1259649626755426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.012057612764022563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.670772031503309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.200734367703644, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066]
    representative:
      id: 9933
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.48639761273077303, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.52969434686429, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6479575253906065, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7551213069711076, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7516997622206847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8482258493241313, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.144781357507207, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5994697340628952, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.03607843751191514, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4667629877563986, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.223736926620779, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.100479017434542, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.27847533490313986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9075172744734334, enabled: true}
  - id: 146
    best_fitness: 9.004188471096057
    last_improved: 97
    created: 84
    members: [10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10099]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4330030980218311, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.572461966249351, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.4005390707051735, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6146778098031063, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8110019362005647, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7758774255428362, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9172956081498869, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9434986220628477, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.932046666946993, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.051252434375117506, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5160791583891237, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5670032095183744, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5934897884648952, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.60658864019902, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2508286521642146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3422680476547575, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8824321131057968, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 94
    created: 93
    members: [10029]
    representative:
      id: 9905
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3418062491754876, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6358078466464374, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.02079355242996858, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.429418450885323, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.684343459853151, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.503682571334661, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4872898122452325, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3432682704598986, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.39819173848013667, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9189393442900748, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3891838127997824, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1020099903961071, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2371484808156459, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.769624247079494, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8377761076144989, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8477164920606297, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9934035189605627, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9402896421023756, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4394777643285729, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.507398872699338, enabled: true}
  - id: 167
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10098]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0363591902960792, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.476750443306731, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5224886721206172, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.354426847261865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1975834504593923, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4575779399078428, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.0940789637490416, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5885011457568494, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.20356768490478316, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.8573603708934487, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2891258598946562, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8811937720980614, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.45753197422099556, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5664294670862995, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.29727326042290225, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7740310761008302, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3760269070894334, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1203282328476152, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1849337025649336, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2091715578628826, enabled: true}
  - id: 170
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10009, 10030]
    representative:
      id: 10009
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8268878504786671, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.1244096312434215, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.10941818011411164, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1682217526562424, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4938917253510435, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7593095191935391, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.608366783078775, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7552395874186288, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5509555705088094, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3286359999794768, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.299760629273232, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3533057464866183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4787977071036988, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9574603674961921, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.1077610390448624, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5781564704000094, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.16332562464773456, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.306960619954442, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.2224533521230487, enabled: true}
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
  - [45, 10, 1.2682494388796244, 2.8120604541595156, 0, 4500, 11, 6, 20, 0]
  - [46, 10, 1.204579395489503, 2.8797980376804535, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 2.2852216123560507, 3.751704569911119, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 1.1141434987982068, 2.530324120996399, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.4299237950080104, 2.975290620625253, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.4203588676420242, 3.1955801550171494, 0, 5000, 4, 6, 20, 0]
  - [51, 10, 1.2111079680218684, 2.947399151754662, 0, 5100, 4, 6, 20, 0]
  - [52, 10, 1.5869211986140506, 3.3787249459478788, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.2184425988472452, 2.8427855517145053, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 1.0681691841010124, 2.617586922860062, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 1.5000354163033143, 2.958347912647962, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 2.3066926384836055, 3.7946594414337036, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.7558728008380373, 3.459662143829348, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 2.151517783185399, 3.658174946996335, 0, 5800, 8, 6, 20.01, 0.01]
  - [59, 10, 1.5780638937434452, 3.026892933965234, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 2.0101754935600358, 3.422634687100113, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 1.669892237257231, 3.344439382497538, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 2.0519478156024253, 3.6062170793157944, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 2.6171653319084047, 3.962674085000999, 0, 6300, 6, 6, 20, 0]
  - [64, 10, 1.7288740588787734, 3.1808220423360996, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.8054877839529864, 3.398221381881125, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 1.8907651009065316, 3.4549890221968624, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 1.2735358594878592, 2.869418492410888, 0, 6700, 3, 6, 20, 0]
  - [68, 10, 1.259253361208876, 2.7617026238993203, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.7546216811197064, 3.4113644026785974, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 1.7515977296963539, 3.365190550276682, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.0864405083335535, 3.2750895648358114, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 1.8955880012568826, 3.4423476171130165, 0, 7210, 7, 6, 20, 0]
  - [73, 10, 1.2740279687947178, 2.889170317020769, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 1.53388364798619, 2.984403642127494, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 1.6418767318958445, 3.090405252262044, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.4851169126757506, 3.1094404073400446, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 1.5029686623400424, 2.7769344989966136, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.2887960924068491, 2.899793256387653, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.1270833531705073, 2.597587622992121, 0, 7900, 6, 6, 20, 0]
  - [80, 10, 2.485474830594069, 3.8364340126996734, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 1.1704154282238513, 2.7603753740804176, 0, 8100, 4, 6, 20, 0]
  - [82, 10, 1.5426243336329777, 2.9563498308263347, 0, 8200, 3, 6, 20, 0]
  - [83, 10, 1.7492156460685515, 3.271218816369235, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.41421223398048, 3.6093866095235994, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.7116870254418501, 3.3061566933210016, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.7109979013789423, 3.240614482847177, 0, 8600, 3, 6, 20, 0]
  - [87, 10, 1.2382172038020782, 2.8381553505679737, 0, 8700, 3, 6, 20, 0]
  - [88, 10, 1.6991498798703644, 3.321891913265341, 0, 8800, 5, 6, 20, 0]
  - [89, 10, 1.6324979266639814, 3.2300944040949853, 0, 8900, 5, 6, 20, 0]
  - [90, 10, 1.4592966586697502, 3.186516843261333, 0, 9000, 3, 6, 20, 0]
  - [91, 10, 1.066333500426864, 2.614138863302208, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 1.0322263507072098, 2.1810879679251496, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 0.7059196039911414, 1.7734354388757214, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 1.1681096898104775, 2.318601263939979, 0, 9400, 5, 6, 20, 0]
  - [95, 10, 1.8662904778494593, 3.2791669710015876, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.952371987618007, 3.558015392594694, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.5870560520615768, 3.1175345488714057, 0, 9700, 4, 6, 20, 0]
  - [98, 10, 1.259418558461622, 2.7290554983600126, 0, 9800, 4, 6, 20, 0]
  - [99, 10, 1.5287346781504392, 2.987756117610795, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 edcd54af113aac93
