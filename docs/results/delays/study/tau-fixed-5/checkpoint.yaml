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

rng: 8289142741660184796 328789688700451923 16797846785455726848 8350264110770996280 9996386694219714641 5477153201641160102 18286322838441721525 12033796360956070601 395807356446332861 6360966516328201405 8398440215010690529 7197600986162639112 16330486908525281450 14934156179618768054 15307831096088298587 10062309260965633417 16682586996546694316 288771224433406715 2584197763362623129 15569358257362720665 1243833130027420470 14466010970465650861 9924699934876113149 8587226515568966073 7618623504041617706 1116934162333334454 9766967322372386442 5694158792913388986 6785019949123160619 911083914177143858 17274944563832836414 5914890225492942004 9249538942193802139 17501682240902684990 6575253727473770930 4850335437942926186 2093650033431442530 9572319872890375911 3361515502940831445 14069233379831661245 17449702253702872705 11544519353857147733 3304546324514170604 7741897535171808666 1336225605602385478 8869477769329893165 5122638722667102989 18355219554882340383 18343125794859388922 7427108350330389081 9257230781647838227 1640084179134163684 18393930834581992583 129395172426519111 8068831220240957619 5713355568521491987 11269623058060985723 18087961429802633567 5074024779332826122 7529613351635474453 8491692564133682661 10244368697236312381 11803789031072503090 7240383824088425859 6341324510010607790 3447055698092673297 10917180187016977573 10181513503337649544 4072904800458842281 8414444124486478274 15480954612659466763 1134507834967812836 9851657923719294374 1042745071439254628 8052672469856455666 536087591708565080 7070804220007745216 8944090057498948686 720982124269708599 7083118027680067244 3289187530312381153 8127833430535610572 5264626995645704948 14400826017239449916 17583352129929087849 11745121006453743390 12295155600235452346 15125849176203916106 12765477466106528157 2198747151520863656 12338228053544097882 8239552015797166003 4297684691981529276 14463807706239421197 14820642518572334452 17556613082855821474 3812519710912706545 9143753068329348769 3580630892544208689 5645537187638036202 13561776908650550093 17747966794742326601 13124814384295384468 3476307742964671426 7632008787298777763 15822270521205859292 4214916899669074332 10080168761484698123 16714245282353928286 1963123880109439980 16471418106639750660 1808201454502593479 17257528781598090681 4287810643511016816 9933748385684976487 17844993701590964247 18184312081393442622 6058558944381757588 7718541306212610077 6228805303985888632 5306695201708985509 18041081508820003429 7739337985236486195 17578642652038362360 4033318485737656945 5849285397004242076 6244514709165741103 2121725545129666831 16719101920908439239 5790579933835460130 9693826342925782332 8824316601481621239 8313237264485042326 6287096155298496810 13118776318886698256 10167652073271891825 8198154721095710685 11790078341932212421 4369821706672806062 15017429342832704949 14453812642264678531 13666836233042941397 15630024943864295773 1155747477716526031 7523882693062524419 6919366298613397967 16134859720852523085 2499735146399906933 13844028460393404687 9436540139625729778 9278650715862914040 6442517299754287104 16012139337695710507 12842774129323963462 4497452526445950092 2251137080071825654 4602791506249986809 1537509199360346267 1131882386040335275 2996534112932680230 2217018361588539354 1016129293205129210 2390231338492882303 10647103511444947660 18218887086035363708 12095569530166143946 1321558237984902078 15886803026280337984 1021617161609953684 7085507706652479720 3994412299449565345 17139502840401228453 472865270191608368 14289890610584701543 12303420930506250273 8153238755793004653 10552931162239116963 973810319948931308 14202490042856694061 2532011060391176288 9592449336421801254 8909257568856005352 320406644447680218 5504519610006876738 16319038817337382100 17995736097748269744 13324175290122630529 17806944038811068578 15045938645005690153 3314421893100870922 16863424532669555510 4793037036927745441 95446481458918961 15471589340744961131 18184568295586925110 14582603105814049421 2856397805257126811 16454822757652860233 9041547204896165669 14959944549614563987 16301745988333992134 1192874463434014172 5408970795694821116 15772147599860506910 18371499532192899330 7906003991708154935 17562768872962716824 3250126694661679695 749104298218684390 11796765831293102053 8593423791389789502 8203527435977940950 9409000954483862452 12769727987178459988 17312329058864157511 16281536190248798240 11244506166970091890 5189066699884102937 16995310801619712841 7669221381786362737 6538311561719154704 1043405886501628649 4253074418772019835 4843771520864205427 14811666043956923434 6841998726228809202 11970594901248049159 5966234216998906314 17757373824413794793 14161392278712764284 1576435960519853547 6727472678547769765 971063102858096797 11375539297084448916 17185116287550238008 14274028019809970664 4277956404908631092 3454453216900578270 16120729696747240962 2484252376648013461 4099708117835649615 15086128323397190238 1696581226321665935 17548499410348690990 11727482736886982454 3137116979804768314 2599814292255226967 17515243502770126584 9340882198545429905 12485201468649543094 15672507794627739327 11513066448446597259 13673102721625512476 749850147261445061 16006748672249041566 4330962728497550901 16471292302563783935 10624039070560772048 5568989471299437508 2600756459585245602 9052982665638439156 12641040687529712170 436849321900179021 2714654082144497562 1192127542307412361 8450959222485397805 9293788425238338387 3890672309311738218 6377135051225797804 5046374280506797748 9197156961047443191 2980979559846121101 15094895709704698966 16119535695792324828 165549393612274651 17218759579045240327 1879160085313921162 7190077283815328807 5461185489128013611 13288864820612394611 8487423906480030713 7945524582774128948 2500329598724611996 12358560816151023467 5981951119804991210 15466423766948791238 16814858286974825820 16084324506162707069 2147975928449920218 3988028809687722692 7315118685113878239 6178852058035519049 6860147838764796721 5555926282523454451 14537257749324100072 17053177113340424725 7783698676081723496 15962536404488256276 964820089138401433 9727021074597277583 17477470442661155585 16793428681408910622 3084518658837169721 7099905688510529331 15661095198355246616 8271954707506879743 2923181847278601468 11818069720326257029 1958163482378830569 17763141346925113714 9478015417444293709 4053502452189687960 217
next_genome_id: 10100
next_species_id: 182
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 12, 26], [9, 5, 21], [10, 8, 23], [11, 6, 25], [12, 7, 27], [13, 6, 29], [14, 7, 31]]
  splits: [[0, 6, 11], [2, 5, 9], [2, 6, 13], [3, 7, 14], [4, 7, 12], [4, 8, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9578060583198487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704230226198983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4294027816167487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6675337044314686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7642159174809569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2452990962282464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5500346674718622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.026221251494161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810089246619898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4898227799415746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3785184188544792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704230226198983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4957974056929795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4140262021338619, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6495198389613533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8438545029825766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19849533907656047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1981551019535792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5290545862385204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4972454127674397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19603632857637177, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3114205180624863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.312428185309232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5098804513280664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04321988640833896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14040499319698285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.6474425430625206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7574982819466238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8145281626012935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.520146386523285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.958681283298176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.312428185309232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5098804513280664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9383149804027751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3410630910052277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8609466932880432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.008906521074224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180900728014041, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111985847002746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6607579639297299, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3739839861997907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8702750169438745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9578060583198487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3704821771313247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.01546592641696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5935710257127027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1432876863818931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17966401240840735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9360248848205934, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5076053707557069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7769737968079407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26385478712488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1378524874839233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.228359448758146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2037377002787319, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12044185149443751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30740149475968526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4753541340220644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6904476451154262, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5724574043829257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0160009876548202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2238213802063107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7775433272250787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.226770152916904, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.501053696026239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9805205534870711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.301869742030164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.312428185309232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6639228118151195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9933918311387029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.761315369915176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3410630910052277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9831100055913924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07727793996852556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10612196099095128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3391697460738214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0547807639406654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2097067851602996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.494329901452871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1319082553699404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3333107087584017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8043228975299659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10148199977050501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111985847002746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6607579639297299, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0547807639406654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2097067851602996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.312428185309232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31984469953673506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9933918311387029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1319082553699404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3333107087584017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9920910167344317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12638778745171575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5437761545494789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7894749420094778, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0547807639406654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810089246619898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2097067851602996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09151565901254155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6658336773211453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37116765696207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3812841248488039, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5290545862385204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6017287271113281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3310545558471077, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4294027816167487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8212360946858394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15137767033608784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9718271545881265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.546860366965089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7538882760017982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6793938578365505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6270589835795186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9805205534870711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3408147230019543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810089246619898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4898227799415746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0656072484730594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7021222761195451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1987553338290695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5693608758926982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.439672784701044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4614968228104085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19603632857637177, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8308834186643188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.006046416012571755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2097067851602996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7660606896875688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9184007444054014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7616918144668712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3570325983714606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3333107087584017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07051140862045455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111985847002746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6988768955395264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6607579639297299, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6223049804826162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2827411240219204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4753541340220644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4294027816167487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9499614134067993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6298367893779577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5372189595557957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6015066694899447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.565187240082538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4294027816167487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6476001878120894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9362668226766284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5276374440949072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7848653019613476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0276104396986896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0500479908276987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7047902758475019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5938176340336705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8063073077929193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7788000594945093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5467051432644316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.181859716272458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.323004998513003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9805205534870711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6607579639297299, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0095437283186355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4670301812598596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.023367985467564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2523827591670926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4044853308104791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8695127586149504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7134542946945819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7275217842771011, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4753541340220644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7017277472030349, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5131040082569313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2100973915031203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8432219812274215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.312428185309232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5098804513280664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9933918311387029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.761315369915176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.670325736028347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3410630910052277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504971489881456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5789047911738529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2178305706002945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08449181828006663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4026849011796085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.616945974256168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7769737968079407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40927264647193323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5645702513340471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3826602685593494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2037377002787319, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12044185149443751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2397459101348547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01294440050325868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4294027816167487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3399881304474275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3414880057320278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3333107087584017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.015476607216842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4341089852736153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.496870914569199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.640417158331276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6607579639297299, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7193819827324783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.656089733845862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5192384733973854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3711018536203696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.023367985467564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2516772810264825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34001498917565964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.570573952173349, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4753541340220644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0547807639406654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.656089733845862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.845261242958025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3960611203262394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43533228660184153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4753541340220644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2072248775801298, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.477637011204399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.006417131772218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19705692974051048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10149100327367479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34001498917565964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111985847002746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4753541340220644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9559975178388487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.019131840627041208, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9774777797155236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.312428185309232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27236490542916436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3414842472947153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3410630910052277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3385598938121298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8634760589627775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28929775500955984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.022824812707098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9583248567743294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2035835908982033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26385478712488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18532804896455563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2501033332193239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29349515870037196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208137845758781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4294027816167487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5981204841511244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.200985638606557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9680966578855372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.389447580857663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4708097393564184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4363154383901424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9805205534870711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4272552841267219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.656089733845862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2575695796573182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8471234046018794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.118281130601715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34001498917565964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18135326049308043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.25432105371501, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0469667057803944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9578060583198487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6213662285602501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23888103547373563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6430371731875433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.500790677840292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4062035280517192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1657632464060217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.042854019523309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14616560334885878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.971934187821843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9644078272834676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8310038180305608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22313154532155188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.482450555380872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9805205534870711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1497942706672157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7788659122510125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3502514684175821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7588006053820386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3410630910052277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9857680441077292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.56518686820729, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1851678488997241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4655554078401702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.023367985467564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34290525917394266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28085145275402623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49327718080870975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8757742343639223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0170912282307816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0547807639406654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1711003878692243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41730672570015453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11640153483880655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9933918311387029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.761315369915176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0329809384720354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29066551824474396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6897725248109228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6316520468034532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14560332536940845, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.711730805131915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05092722252172638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8196256382461935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5098804513280664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.20662333937516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.761315369915176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1934854390449354, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6171899972973955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8960368753440466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2653027589234545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592708717674118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.227822555125203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7703982901676147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3286375158635426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9499785507530756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6737485571428703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8803478921261443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592708717674118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3205843115405544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.855242039188986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.558315397676431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0161471400765294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5124424776350739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7703982901676147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6223338416080104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4679659213100016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2754002304438019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9889814906592824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30919979925352126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13471347149361346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8803478921261443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592708717674118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3478254989184674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3286375158635426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30919979925352126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7226577051076457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6737485571428703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8803478921261443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1496813793744969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8765322145118244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7886190838410194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7703982901676147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7733867342866166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2754002304438019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8698176102542932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3286375158635426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.030894749402351818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6737485571428703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.69217901733958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.602381268098592, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8154786740752022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.714149690834529, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8573485131264165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.504469292528038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.227822555125203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7703982901676147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4178281789410252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5660639738017861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5409909098698042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9499785507530756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14536738612582123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8803478921261443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7820171583340452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592708717674118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6343537353764395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.227822555125203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7424713134247034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.640912076782005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3286375158635426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9499785507530756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9858951416187416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5828347400246563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.052985817573914, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1927902766702576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8011506733604439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.160800359199754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5615019476955353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05691435727116548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7703982901676147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4679659213100016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2754002304438019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3975939888415136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30919979925352126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5952927238196617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3699720927706362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.802446247486017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9218465743158806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.227822555125203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2768324387602095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.397329279156169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.698846275347848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3286375158635426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9499785507530756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6737485571428703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8803478921261443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7832704580427107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7704920837837013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34576736454357976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8786911774836816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.785194481062954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.105183031964849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30329442403106754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2141608099419558, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4096706205074732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.381418297591205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34576736454357976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4974038976155621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3878683243374185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9083893024377512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6733546771520993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5123734111328333, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40320675037165166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7746523795001814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.366655391702363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.105183031964849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2967741502385952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4145437020333187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7892675764978767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7704920837837013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34576736454357976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4473996810836283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6445497683422867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6085660085211595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2407611506911539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.559837656617542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3611597664774084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7704920837837013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34576736454357976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609303584792334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20767706287506854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9788296105191128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47954278129988503, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.632301453071604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3617474480333427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9544276402053997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6961990619797431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6776350619702269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19970926392637195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.929886710073661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.985110434528445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.105183031964849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13714056799831598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7704920837837013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34576736454357976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.105183031964849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1992113171139662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880068542367413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8193485287356608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.64356046529402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34576736454357976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24024694476956054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5718558972844683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7456743635629421, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9976801498253396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.105183031964849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.990278538018416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6280222404868634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7885299930411296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.897840648986806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.346822847393044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30346016982394297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33044007417209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.944376332692002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4794080380693098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6230148990902917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8915774812880317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2497200487475282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7386496352770582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7657945149246999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3253926975638075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.016524174016351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5327465300356492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42589380322785364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3041862723761612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35349931989875416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1812831362730327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4002971354403666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.239371130975746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7924943337156254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6762027885961794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1940447500924483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6604767783012526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.194767355061112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13906075643893767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6680683373651576, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6241993518867557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6136236179613945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.455326165080218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.346822847393044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3253926975638075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30346016982394297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33044007417209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7282805196282724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725466804409091, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.050497909289566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.25502559325269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.057434204674709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7310202819427551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7834219107886529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47278156722158654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5127897243021613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.953494230799117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5327465300356492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725466804409091, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6280222404868634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48240700112913526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7623150981864295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.239371130975746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7924943337156254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.346822847393044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11023353286738329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06998391546838578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30346016982394297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7988175190173435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3923839517767458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9746863864582851, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48240700112913526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8915774812880317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.413049702587175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3744123121205916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8459212195033978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6395209802329763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.29540107816756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44343988710561605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.363572319911666, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4431643337297206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6816982422154978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0772542036316155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5670454905310243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2030161052547665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9522536012205098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08874263352757211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5012921535320446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4431643337297206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.234343112416667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.159834835252283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6783177676157064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.585252231870015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9941342158838854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08874263352757211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7653044598659573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5327465300356492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9677663668314067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725466804409091, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6241993518867557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1925788795485213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2227632997628617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2925460023950865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.7166782932068427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3253926975638075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.953494230799117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5327465300356492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725466804409091, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6280222404868634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.051655933866483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7885299930411296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.897840648986806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.346822847393044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8227168303294399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9769953023518988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0271806620022037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30346016982394297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5123366775086384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1868235107941498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5159401927702403, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6280222404868634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1551178648692377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5280695974464398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6635169391964596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.12920061779999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6395209802329763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44343988710561605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.204138090962357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1551178648692377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358891462259093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9333606063006071, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9446273401602931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0438235367680586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4286247181842331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.680721700882973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6193306395351778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.819953314191083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2497200487475282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1678689614793756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4025494719569995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.262152514574101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2139416727967298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.890690561819093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6241993518867557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.22560867440117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7885299930411296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.955215912535921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.779421807701481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5531958915852805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0980282045684806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.085025093282106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.953494230799117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5327465300356492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725466804409091, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24590652769513685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0377592705180945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8993301626013368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05273581934829907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3253926975638075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6455638833209043, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4386471239798855, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4431643337297206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0455326160736607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.234343112416667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2143363428236416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7294629303515463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255778518004995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9941342158838854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08874263352757211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6694442445082742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14799256172832642, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6907148433310804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48240700112913526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4002971354403666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.239371130975746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1712771395451237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.874991857223804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7618330481921066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8512627881414288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40264152250873275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09802610523061173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8195007333605105, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48240700112913526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4002971354403666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28903054697914854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8473474108248056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7924943337156254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.825253053080202, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7618330481921066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.194767355061112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16279486632000517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007193740016749883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5748615752986967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9746863864582851, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6540821944108147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6390653481146726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27314513829796994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05475876263065271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0696179016372407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1615445677047267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8478037251886531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6280222404868634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14585712154639857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.869154704171166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.762768981413821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8554347766596869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2972593888219026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7885299930411296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.897840648986806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.346822847393044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5848415487367244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8672047572604201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33044007417209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.944376332692002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48240700112913526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6241993518867557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.245714378639259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.938407095001363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7924943337156254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.650042252188425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4090963458841246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7618330481921066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.953494230799117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8280775426591558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7525444852547194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9746863864582851, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48240700112913526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4002971354403666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9611429426147449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.239371130975746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.434498406035572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9808938406848332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9138870925266529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7618330481921066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7422903128336307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11664035297992628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8900514809252913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9746863864582851, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1093635606846715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9579383130765633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4764604699745754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.124837570865184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1713095119500245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05273581934829907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3253926975638075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6684046583460614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5327465300356492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4386471239798855, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6280222404868634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6816982422154978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.234343112416667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6359065897970375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.212555741898467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1968678821348286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9941342158838854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5996698587820324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08874263352757211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0716953689601665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4431643337297206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6816982422154978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3548208313160264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7075468807465245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7294629303515463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11632205150214159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.636261511731471, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32208291739176326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9749196830872382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6438854259078303, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4794080380693098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8428372369205172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9571681570099901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10547396664995656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8915774812880317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5640358291571235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3773543069903251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.897840648986806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.23867067443674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3778331275671905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44343988710561605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8569207511853526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0991876460061762, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4794080380693098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10547396664995656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5529720672029232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1500719281599816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3744123121205916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.662833949378102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5996591159161849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6395209802329763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44343988710561605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4794080380693098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6153418831612154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5925787833066596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8915774812880317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8828918355019968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3478681780269461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6395209802329763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7446024474913864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5026485923676434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05799560118243058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.262152514574101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44343988710561605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0037562535048524595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4629900063291075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4794080380693098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5689177721256544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10547396664995656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8915774812880317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2497200487475282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4718321693795049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6395209802329763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.262152514574101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44343988710561605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4334410313883976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5062063828506917, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.328616904123579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2181265938244103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.397216415230993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5631723867719766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9902357338952329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7214101003295306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9883991208090406, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3525490852125266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1660996148274922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18675237893142044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.397216415230993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4423833224862794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5586779783500817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6419787803792824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1882700530664838, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.558251971297193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9902357338952329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32666291491838173, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.271325857164526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25943686894827367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.41346496649681, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.775835907023645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09107476235716128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1817474655935754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20428991056498982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4453718083950358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.269102674030362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6681243540510334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36698871297919233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3929332976567426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09533725653032366, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2333331809607233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9398777781786358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.995821862121523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3981808943517002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.681864573680353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9014259383651755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.725877021767134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0188715193812659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39876611990120825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10187050791982896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5649900549970845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2333331809607233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.105462778852971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7525747041262227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.995821862121523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.725877021767134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0188715193812659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4462635061472014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0014943433955434196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5649900549970845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5928281467452403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.995821862121523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5405368614253276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.258521297993571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2610027461651336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.00942637638344998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7434225251174627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.062247079899883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9241928035952955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9629125544107664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28843772357632846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2181265938244103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.397216415230993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44809933317029205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3672754488454146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20428991056498982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4453718083950358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.486329370277607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18622524405784627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36698871297919233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7214101003295306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9619593571562703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5878219403225763, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2610112197370986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.639350847819653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06304893452673926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.444434633213714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7412994854033208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3672754488454146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4453718083950358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.486329370277607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5009986417721202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36698871297919233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3929332976567426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6340908144775457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8014481526766337, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4981959118150177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.639350847819653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4416920922146685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4336502088480658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.444434633213714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.828114458038269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3672754488454146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20428991056498982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6064602841048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28975862348805453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5009986417721202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36698871297919233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3929332976567426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34157680796368606, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.781404288908801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.639350847819653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1579890399791712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06777438949503023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.444434633213714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9270892677717107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3672754488454146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11720305041941614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8754035737681388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5801880831823404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05671939304684909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5009986417721202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6065363429989048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3929332976567426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.436512660058702, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2333331809607233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18411733146734405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1687278632128217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.995821862121523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.954587270293494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42970998454282416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39978354834392604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42541242384262223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.062247079899883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8416025451751008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.417292014480024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8093688694267964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.572316842605403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009795406553658736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0188715193812659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.192672170860023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.609958669782028, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19123862447844708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1189184868490512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07074285650380063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9883991208090406, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2333331809607233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13821452008075352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.995821862121523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.119757528998019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7611794703615757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36101597692167725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2209329579471722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3729676070571837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5649900549970845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.860425482987508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4917848171384889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.444434633213714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.62945049071526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6346462505122803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3033802853722185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5107701327580192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5649900549970845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09533725653032366, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2333331809607233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38920262933473515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.725877021767134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3672754488454146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0056551328877337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.486329370277607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3526459933288979, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4374573631998029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5618720901646945, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9370763615335285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.328616904123579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2181265938244103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.397216415230993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5631723867719766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3033562941421406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.031403786877929385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2590756509426253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9902357338952329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3308841698096242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.974291864053336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9883991208090406, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2333331809607233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.995821862121523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.725877021767134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5462797182299477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0188715193812659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13360086654387188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2605468549713117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4981959118150177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.639350847819653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25943686894827367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.444434633213714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8962577366516162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3672754488454146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20428991056498982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25774385980909686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.486329370277607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5481323645981826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5009986417721202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.662096110650219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7213662897100623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.338779193882199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09533725653032366, enabled: true}
species:
  - id: 32
    best_fitness: 10
    last_improved: 41
    created: 17
    members: [10080, 10081, 10082, 10083, 10085, 10089, 10090, 10092, 10093, 10096, 10097, 10098, 10099]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.043129303487651136, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3430749572184766, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9148628910404566, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5750154472947588, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4229002166480124, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8116811318133923, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 141
    best_fitness: 10
    last_improved: 86
    created: 84
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.880059342837358, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.48118505240321774, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2751685185179646, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.07274640508684252, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6584505943960243, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.23894016354313874, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.39269430639455105, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 92
    created: 88
    members: [10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4895575020622434, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.21549665080704705, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4439903275852077, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0361283260588847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.30169906489764675, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5970068692706991, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5338850080442095, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4624864638313122, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.3373617140343725, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.238157307841321, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.376833378596505, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.15733789873908832, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 155
    best_fitness: 10
    last_improved: 94
    created: 93
    members: [10001, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10031, 10032, 10033, 10034, 10035, 10052, 10053, 10055, 10056, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10072, 10073, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.4431643337297206, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6816982422154978, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.234343112416667, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7294629303515463, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9941342158838854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.08874263352757211, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 164
    best_fitness: 10
    last_improved: 99
    created: 96
    members: [10087]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7193797618379265, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8220514564556183, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.701780984656165, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.487060626681741, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5666525910426919, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4380390313228792, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.652956023389039, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.522387516684831, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4104720591745954, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.20902396952104163, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0646422242159164, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7192695764614183, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0260735272259798, enabled: true}
  - id: 177
    best_fitness: 4.297536131056311
    last_improved: 98
    created: 98
    members: [10054, 10057, 10069, 10070, 10071, 10074]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.6403714157169826, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.0032272594656986356, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.050060488566393335, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.024409824409861, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.439857404915535, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.009846869803961406, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.18452207104154347, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.307918364786393, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.073093314548308, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.8245906185977008, enabled: true}
  - id: 180
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10000, 10002, 10005, 10013, 10030, 10088]
    representative:
      id: 10000
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.9578060583198487, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3704230226198983, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 181
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10084, 10086, 10091, 10094, 10095]
    representative:
      id: 10084
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.271325857164526, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.25943686894827367, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.41346496649681, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.775835907023645, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.09107476235716128, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1817474655935754, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20428991056498982, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4453718083950358, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.269102674030362, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6681243540510334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.36698871297919233, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3929332976567426, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.09533725653032366, enabled: true}
champion:
  fitness: 10
  generation: 14
  genome:
    id: 1402
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
history:
  - [0, 0.45869920280576154, 0.009383464711233127, 0.06244287513273736, 0, 59, 4, 6, 20, 0]
  - [1, 0.45869920280576154, 0.021122829871986926, 0.07896290656228154, 0, 100, 4, 6, 20, 0]
  - [2, 2.1277797139073544, 0.03655761309860703, 0.21969575545669634, 0, 260, 3, 6, 20, 0]
  - [3, 2.1277797139073544, 0.03483054710483645, 0.21924834904932078, 0, 380, 3, 6, 20, 0]
  - [4, 2.1277797139073544, 0.05833539174705912, 0.28090662329956056, 0, 414, 2, 6, 20, 0]
  - [5, 3.0415918442928525, 0.12176468129462979, 0.45853455210470834, 0, 594, 3, 6, 20, 0]
  - [6, 6.158299082339453, 0.23713591201781933, 0.7971651417351949, 0, 650, 4, 6, 20, 0]
  - [7, 9.567466121405506, 0.5279750653577736, 1.7732640390940235, 0, 786, 8, 6, 20, 0]
  - [8, 9.567466121405506, 0.910399448306149, 2.006847009057025, 0, 871, 7, 6, 20, 0]
  - [9, 9.567466121405506, 1.2240125999308322, 2.3283390118169227, 0, 955, 5, 6, 20, 0]
  - [10, 9.567466121405506, 1.0950022351991118, 2.364799976074792, 0, 1033, 7, 6, 20, 0]
  - [11, 9.567466121405506, 1.4025897962530207, 2.415035595207062, 0, 1140, 7, 6, 20, 0]
  - [12, 9.567466121405506, 0.720790196146899, 1.7705882450559955, 0, 1222, 9, 6, 20, 0]
  - [13, 9.567466121405506, 1.1016613880836623, 2.206942024146706, 0, 1318, 10, 6, 20.01, 0.01]
  - [14, 10, 1.120669710260084, 2.2558618604569207, 0, 1402, 8, 6, 20, 0]
  - [15, 10, 0.8706647020926981, 2.076076890494995, 0, 1500, 5, 6, 20, 0]
  - [16, 10, 0.9733368791029523, 2.1082932235415672, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.5390264588975504, 2.817644481867893, 0, 1700, 6, 6, 20.01, 0.01]
  - [18, 10, 1.3977379763914042, 2.6188762461473676, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.6505575009913596, 2.9269178706537695, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.4045911935829252, 2.6731405961428716, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.610359693231768, 2.8396635931638445, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 1.7819581990358941, 3.0931446310361115, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.521081034848588, 2.6045855736025643, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 1.7858204684551537, 2.9539395226421896, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.6481810979224105, 3.016094595007515, 0, 2500, 5, 6, 20.01, 0.01]
  - [26, 10, 1.7926874059073725, 3.064357151510409, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.501623579316368, 2.809189170174951, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.8492052469899978, 2.912302977914191, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.3979657044864187, 2.4943719075947857, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 1.8693911781130086, 2.8290716101692355, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.4692504940137336, 2.740443310521674, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 1.3330780511815146, 2.4824402132296512, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.1989799292520524, 2.53082819968536, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 1.9386417652244419, 3.116647293476168, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.2633512072312618, 2.6524982142512257, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.638291955902137, 2.870110479917248, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.6665272090479575, 2.872366362733718, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.6187912387267727, 2.639329993274897, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0927481184154457, 2.1501246508103145, 0, 3900, 5, 6, 20, 0]
  - [40, 10, 1.169952370597039, 2.3353931585614225, 0, 4000, 4, 6, 20, 0]
  - [41, 10, 1.3225023481663818, 2.4264581290792204, 0, 4149, 5, 6, 20, 0]
  - [42, 10, 1.4427396529562944, 2.562290502983367, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 1.0607954530322379, 2.230735198684272, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 0.9147058821276032, 1.8949992759616872, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.3218853900656813, 2.2513841591913883, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.3161896929648282, 2.2804622160413706, 0, 4600, 5, 6, 20, 0]
  - [47, 10, 1.781175575110926, 2.422946324209269, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 1.6657789749621716, 2.614850631840068, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 2.4185164165263386, 3.1710098556206967, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 3.079161157490059, 3.4057814067298127, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.7550167442170124, 3.6105012445490594, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 2.5176463126196116, 3.4690347435953397, 0, 5250, 5, 6, 20, 0]
  - [53, 10, 2.648575362978134, 3.4404439829129223, 0, 5304, 6, 6, 20, 0]
  - [54, 10, 2.297611538954502, 3.18769745315948, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 2.6264610466054314, 3.3663101933290394, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 2.9426224076825487, 3.6271659647474697, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.442664175652197, 3.2706768822596444, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 3.1507201813332997, 3.7773047534525848, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 3.1774016955648094, 3.7579958271981977, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 3.400622007136203, 3.808350545010881, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.7890519941049887, 3.5560075534326394, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 3.1128200222315496, 3.8467901124980424, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 2.65709407271412, 3.907682577954953, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.8406230578550535, 3.6573018495991336, 0, 6400, 7, 6, 20.01, 0.01]
  - [65, 10, 2.8622094650271617, 3.7112045589132197, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 2.0530465558930047, 3.2186325471549426, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 3.504038975122013, 3.6341925407818723, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.5998867744068854, 3.4467752513829693, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 2.164776165795677, 3.195195773322193, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 2.5391665180708967, 3.4273607359479503, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 2.694358219806118, 3.503205235672915, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 2.609585338744409, 3.634885739666564, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 2.4907782022777045, 3.2912172908798, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 2.3673575259884583, 3.5028455651704635, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 2.773888341676852, 3.2950686546225154, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 2.276189560815185, 3.426329531938125, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.5693052432934937, 3.325020195127159, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 2.651394481532031, 3.4094370088198045, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 2.9012588154210137, 3.8055347514626914, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 2.8827621431352486, 3.7074231539564657, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.9807615839577988, 3.85644300376477, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.730431167436508, 3.5990511317977654, 0, 8200, 5, 6, 20.01, 0.01]
  - [83, 10, 2.868451478102458, 3.7045666731839453, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 2.530517386397881, 3.6380717823730357, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.9802216255422322, 3.3301228804171106, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 2.2292787190115706, 3.334843906897752, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 2.6923395817251135, 3.3455751905200835, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 1.9656418495415426, 2.798493258977312, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.4123649349101424, 2.89113686138714, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 2.9720424473951135, 3.5511820592867407, 0, 9000, 5, 6, 20, 0]
  - [91, 10, 2.7254954627846013, 3.3964490500204896, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 2.4892172555757544, 3.2177722218663622, 0, 9200, 4, 6, 20, 0]
  - [93, 10, 1.9587980766439685, 3.0617662436823787, 0, 9300, 11, 6, 20, 0]
  - [94, 10, 2.6280068396523744, 3.4376146354860517, 0, 9400, 8, 6, 20.02, 0.02]
  - [95, 10, 2.327334867214533, 3.251601357190059, 0, 9500, 7, 6, 20.05, 0.04]
  - [96, 10, 2.4662060122828664, 3.373541954931043, 0, 9600, 13, 6, 20.01, 0.01]
  - [97, 10, 2.1595795006613696, 3.386518921215206, 0, 9700, 14, 6, 20, 0]
  - [98, 10, 3.0852904689718614, 3.640720629465625, 0, 9800, 12, 6, 20, 0]
  - [99, 10, 3.1975138303437918, 3.749553899445361, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 07fefe103d1aac7d
