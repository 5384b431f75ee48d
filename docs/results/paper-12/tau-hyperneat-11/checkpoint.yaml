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

rng: 3488917590578118736 15178488709021225897 10764009578064711149 1372412248064533177 3364485794587709473 7901098581086925463 5835256110147901223 459999146467929458 17989955987545932661 8744406255268085027 2320910522301909734 3024695955580586542 16290709404191887374 10097375443490323831 12559504408218367631 13073936022065357263 17641732047864504483 2053823266226215945 8807506814978414851 6162543378799012368 14256777010519037766 5836390789654471916 6017554350714966808 17503965667427873635 15136280791491752041 7981772430077520229 10146465576544700757 15764279124220396678 8797435474477974541 13672783330807468602 2426077575869666934 3317206408658414070 18322273443225068219 17372966641345911705 13217713658773441781 15864493344989119122 12472769971893587798 9184805617785759614 7647471794678702605 5875058434221958751 474956738657027350 11692781215123618466 4818550404821165599 17255237127483650494 196173212254132837 3513798375779974067 5891815013720235359 9252077110479021107 4592151194025977992 12518459134925565353 8591944216283881590 11449544108582603434 12977568544303379298 6836603217849509899 6179200363379940517 5202938490304180118 7024026014771731242 6751325887794855569 6305293597379765353 14604838241050698582 11906871534360712372 3749784350335211517 16055636488347955310 12755082482213593214 6887310655247994414 2571618346457476956 8993943530559914022 4077512353776445664 11127821392849546698 14643300764322675023 17645152705069260210 1051272289542785478 13979132490216534002 5947140066229011295 2377972119132747147 7588160842654842392 7510698443561837902 17601592344521248485 18057763566687870673 1941580747673898520 12709124931140343822 3481360203445844060 9491815613165577508 7278478409379604983 15094977774013946266 3949965089096233694 2971805529077454167 14915853050158252090 6813844639260139513 6639692478843505031 10547382211265077207 5010011369333818699 9959209497056539294 7509020839391144203 14060733993670799459 15046880534236425961 2287861896894908254 11045891311892867909 7366054494298063770 13444763928128101439 1387755325762193917 5339742266384952029 16303076174205166556 4849613108199673653 8246368629754130451 2789332155122307660 2329788370234095254 3374383243416435253 15596436298651080468 13701114740176963378 7114141022396306328 4305769124126876542 5049866462119369765 17656527767857315094 10808265676964623602 9130841965529933894 316654320062470562 13985213071899078354 7899035007821420489 4458774238840859697 13399909922505352519 8744026504446379354 13191032043568188021 17805218274726749297 3198036340739964895 18203451316271427224 1909575897113851618 14168895988633064555 1056841082852028767 993742874712016915 4698742723858838024 4465398696111412230 14974288484707095600 10003818844882604451 6249162457430984684 17014908639984713708 1098357836585411052 5512537535604854064 12181798963315233287 11474367071826347533 17033512805385611039 3875810462392593976 5111939494959663821 9939076556728949566 12457605948268115620 7876089994982006702 14890799282676391908 1821679622021620596 17198660980637880443 10774643995545238933 1173476661282499341 1871523290914113094 11602405666970087422 4811683930780300484 14076428689815434934 8688091046648361298 14082087622859824518 12250284677924155366 5170645733725745121 15286817876320655118 8544685099840338975 9791751714814112902 13006891300702576296 12909002453881646009 1696546693401835005 8517822956089374289 174039734200660053 149433395151393074 8481013447265171083 12062300774326705209 570818306481659282 3496708279073899531 7540645612646532215 18116540618331550379 4978483594886031215 456386221116988751 5459393114978274060 4620778605688082785 11105847640202785456 15840729963684365472 2361555476416026598 1960638231107000777 4217713872834649866 794839072595212880 17858013462832664045 12188488144756317001 14119535746334224982 15138664601218901647 13725128733509200411 16904669538024370259 11606111672748500980 13288800306083603727 8067844920179984578 17492237166004230238 8779312272270954220 7544550952604771672 17022469398185668884 1462913893188048717 2691555482545888932 5251643104605974137 6374121995263764141 16571464539782442777 1959299512293246356 1335105249501796818 4098971218881120936 13578921697252274517 3945466922510821019 14907243188833938057 7320688742931362314 7899891011938448563 2391964567657542835 3148865301718989255 13551737136871909903 7860862073827785489 10012257259227447172 16558657558266925775 18085612316076611020 7751796854680498841 7363723101090069583 658664722781151482 12173817427196490425 17871398940708905300 15331741833981705108 2622618735349557793 4839739555554655285 17059886921551496232 15172575224327996879 18440711056073030406 12611969358772403522 9852946719668140901 12359694249706114807 13011278892120038752 5460570978835483097 11156698624852493633 6795807365794470279 12704426277135396450 12971257695741481626 2758223497018485530 16453670078804249215 11046886609273895475 4314931610210411474 15342635716130366850 542369999759924481 1462869047205868841 2830209160362613570 5268745823075758130 12069797564738711261 13794767045156027258 10971108526759531097 2449208270514857405 6262471257607563162 14437812891596078120 15564156232396344739 12357745000766540774 4008221695659930185 9782335268056260956 10474451227111121405 9201343281281494069 2891591796050563029 5534837672949854924 16824657538340089403 14417359583840774788 273091575344374752 4705183178869371716 16492005562217889851 11888125484997775093 13586209587007783498 5516485433506224674 9047607397414079390 6437857792819029481 8347050043202028880 14776951509471187797 538549727058646569 5230640215502399473 5727263308138699235 8301723916936478348 9558239695782466455 17743231732734171659 4928612381787478952 12495590443976881426 12107511371613970415 13036496762572333226 5898943786075437722 6509421196036286648 14736092509078265585 6124158274001340306 18338902217699013439 16011492045660445399 9109787511703332329 17606216601812192968 15980648910025937973 17494670711691863563 12460626405913361437 1010467476534801244 13599991811333571295 1244658004776407461 2419834043769442908 11293918853352288299 14989274469084314299 16443013940450206992 15296976129341977199 7254683213399091895 16443405927306466862 2593848591075235227 17100328904447653501 13926187345984630761 6851305694078633807 9047084603114866523 4847820525541500748 6621071707699102744 8940470539264173924 5180768240811938170 264
next_genome_id: 10100
next_species_id: 147
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 5, 21], [10, 7, 23], [11, 8, 25], [12, 5, 27], [13, 6, 29]]
  splits: [[1, 5, 12], [1, 6, 13], [2, 5, 9], [3, 8, 11], [4, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.327149048409047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4836977348112165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1090431429879413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9733890357863753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05458478376512471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14016666363638702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09902168314021174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.6756497655855536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6966974458159156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7860977727472895, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.327149048409047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6123244181294347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3742649213717929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1090431429879413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9733890357863753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2937889470768904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5164394788401514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3312405342764722, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09902168314021174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8436695506973146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6451375783067483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.7621195497731788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2010635441406428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.765938253526834, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.327149048409047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.462014531242026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7628219792150335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4559175126988226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2322812559570787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.22094334220189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9733890357863753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43919069979508885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6742465213572901, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6366467229905344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14016666363638702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16699522086114293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4765789356254992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.0855208676454815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9700625141841535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1116863490372801, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0345974680141172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7197047307415476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45546649932698813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3965058387615097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.22094334220189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9733890357863753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05458478376512471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20330322076934593, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6449110899389832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09902168314021174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.6756497655855536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7485781656919708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1116863490372801, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8818382734662361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1361880264625763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20164962689845778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3167448487814881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1953409156429937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8534753307150806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1343248051557081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6604406720326037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2937889470768904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1652351510287729, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3261756409331693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14016666363638702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09427498372418784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8436695506973146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.7621195497731788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6966974458159156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7860977727472895, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2316755281990188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0345974680141172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6751236759972803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2400942935930686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3965058387615097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.22094334220189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1308199327741869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146311171507534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05458478376512471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08710368740464242, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456596090705947, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14016666363638702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3853703639903923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.25286741603812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5826896993861985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6966974458159156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7860977727472895, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0345974680141172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7197047307415476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3732395001079869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3058139181829379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3965058387615097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.22094334220189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146311171507534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8210772331149239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5121020791610438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.620471178143905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027647244741949406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5327624119451375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6503753697938265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.183549597605279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7485781656919708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8514627457367316, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0345974680141172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.334606031654973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7197047307415476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28440492362738246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3965058387615097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1090431429879413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7910153224577596, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.473969266712961, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.250500863742913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5121020791610438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1384345503463131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5443267034315353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5011671003729705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.246377021934657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6966974458159156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7860977727472895, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5382725099411807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5684055747350143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.785187332669432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7999712937075185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.554862119301383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.73776937275131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3728509764847998, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05458478376512471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14016666363638702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09902168314021174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0667265805829644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.6756497655855536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1759691767638443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7860977727472895, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8345757333700379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2844355276795567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7901098202611059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.029217703819493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9704511741189441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8534753307150806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9733890357863753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.028926474420445547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.640241389372429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09902168314021174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8436695506973146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32680413180022383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.6756497655855536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7091051048478293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.511941860142528, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4770569055309581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0345974680141172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7197047307415476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2613053262398815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9780193657675511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.358766800373581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3629825681420718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027647244741949406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.447259010225711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7485781656919708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7860977727472895, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6499984151571407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5273938743200453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.892259756393794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7197047307415476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2400942935930686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24588185603808266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9345570312617759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.22094334220189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146311171507534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8210772331149239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5121020791610438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.620471178143905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027647244741949406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40089932704292025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.183549597605279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7485781656919708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1116863490372801, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238109214130668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.327149048409047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4836977348112165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8797758875933883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2322812559570787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2517359391941776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146311171507534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05458478376512471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0907542647545099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8401973579423627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0893495019202098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3627300088142245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.036209001017695086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.7621195497731788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2839666998958912, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2969499389848349, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.327149048409047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9883358358248853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.59992073106807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1090431429879413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4709674791863868, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08618042281304032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9688672251263633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09902168314021174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7128390651232972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.330188136535076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31334427806734494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7860977727472895, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238109214130668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4368224565309804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.029217703819493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.371156602365877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3289990243126385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3120881937609177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28515129186316646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9733890357863753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05458478376512471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.384956727327645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23055360705697864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8436695506973146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32680413180022383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.6756497655855536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6891973725381322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.511941860142528, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4644900660249829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0345974680141172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7197047307415476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3238354249196282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.077275141519042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3965058387615097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.22094334220189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146311171507534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8210772331149239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5121020791610438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.620471178143905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027647244741949406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.373595840710504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5383361030988216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.382052985380705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7485781656919708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1116863490372801, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238109214130668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.327149048409047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.342749512953192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.029217703819493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.093707975040753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3289990243126385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0947545149716094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.231878025171506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1343248051557081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146311171507534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6955713616698203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107606669444522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0893495019202098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09902168314021174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.144382678685919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32680413180022383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.7621195497731788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6966974458159156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.511941860142528, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7742846591419388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2830587353558087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9573679918844455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2400942935930686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37164375586100634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3965058387615097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6519234897194197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146311171507534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.816544645452953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07138929696294538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5121020791610438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.144657229904341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06740914261556319, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3074598074012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.304111831730511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9730848985800469, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1116863490372801, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17018594046633306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031150229195130885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.516304551821549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4655903125407078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3759068420251988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.226040120972256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562944937640078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6518220413302207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14619777701576503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29296820815309865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6609788526898922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27791761287966127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2170679060781382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7078505590540906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6914383907816178, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19629851351110128, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4511616972145126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0749510473218606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17018594046633306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031150229195130885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10804339337304236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3081810233120437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0441418055457694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.803865796647354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.460009017921903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1656209805549358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031150229195130885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.257156270317251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2236957290263063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1865363031489349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2158111707848649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3082209567115761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24448103199574422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5388868534115638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0021926288771509372, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8214105124176228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2261770768859337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.300308394104046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23980826814361192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0508446759106944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.630376997691976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031150229195130885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8330656157912388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1207307633309407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.733097500031973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6828870454637204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8997856082026204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2236957290263063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0408017185949525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2158111707848649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14619777701576503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031150229195130885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.54768422643015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7189521433865353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9791231262954891, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.938879631225225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33027825610408534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587870199358545, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7603182407745929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562944937640078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2158111707848649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6652231853862807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29296820815309865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5388868534115638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3135442597337773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4180205673802787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4212964680149395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2261770768859337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24659016549221024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.501754958152843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.199893202590422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7603182407745929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.226040120972256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562944937640078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6518220413302207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12715982877657117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29296820815309865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27791761287966127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4180205673802787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4212964680149395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03358766961018933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6914383907816178, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5957653693756424, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5878876432584355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7603182407745929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.226040120972256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562944937640078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31953046011847563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7168163543354865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29296820815309865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27791761287966127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4180205673802787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1980300293181503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4671052029972518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1909801948206757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3863307655858365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7036942077429285, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4639731648144587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4174018837834559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8033503166697855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.760496311156307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4581072339966814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14619777701576503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1831622848413691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5388868534115638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3135442597337773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3686232826879554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2261770768859337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2680109849800656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.088786860765151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9365569954690226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8168607520539228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5105190029974969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2158111707848649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5217473753024255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24448103199574422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6230319269388481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6259257520529361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6029205114350229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2261770768859337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31174262319624313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2845403134617803, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8208273760650355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.78380741187083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0654013318680546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2158111707848649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6040858054164795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7649893374737426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3135442597337773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0841372311631476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.662104877621888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47803711214716216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9145760076441484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6173434578627361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5082421656529341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5660219125687949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0982512627425556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562944937640078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.460009017921903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7168163543354865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3421680046855291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27791761287966127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4180205673802787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4212964680149395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4212127239514984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7078505590540906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2236957290263063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6344508573796197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8063262512342328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7992119721269056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22415564006693817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0059624618785328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33090601433772143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2434510844358544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.569473856416537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3787303128373374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024715980395267484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2337841186373025, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.460009017921903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031150229195130885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0973650912328849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4296200098647275, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5898890418944565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.051078496701993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7246096917127507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7168163543354865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4257095746509143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.325902954480707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6247988549091819, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4180205673802787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7620340349539575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8242372072017918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6771942520993125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1552519741967937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.460009017921903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.031150229195130885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7649893374737426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.002050179485603154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36048653056108904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5121861480180417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2569202779234034, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08515616155373684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012872073339647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3024726895273655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17018594046633306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22836170851321802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24448103199574422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3135442597337773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9123189511180034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21654729571797637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6614929214018175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2261770768859337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7459493153834538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.023835375526394503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562944937640078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.460009017921903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26162750853213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2274353469333682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7649893374737426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464745320653174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8212286582303902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4212964680149395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8258838693771935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5807387342819992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2236957290263063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7478873929388532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.797599674549238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15100371911357682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6463698011525745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5653321770575335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27781315664046047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49430564755184836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24448103199574422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5388868534115638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48424093328164797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060983030951532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5843235361914476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6831731449490445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.572897184232629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.171258730894487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18702452964679672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5625060504470404, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11444695205660832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26469369943584814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02688023693936492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4327444933100564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2981937148706175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9018794526106308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11444695205660832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3409909620128946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2732220894152657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7862861013895136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7715555587306823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44315041668572186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5672698038059242, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03135888223441963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7893452602286404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4399141180308066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.47103332015377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.565002536097659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4726059012883996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7910107507609695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5041820740070309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8155440612521665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19500045396425025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3409909620128946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2746172527663072, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3922419866263662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2643270430010807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4368782219602365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0371048065000862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5041820740070309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4306904530482121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5645846940548045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46439021469548747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7742013472512883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40572104249444085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16331352493314788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2028835025086693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24022326089905252, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29012608595635603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14750626888738785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8311309231196645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09659224938314398, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3559036561450564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5889175760841617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0322226976343169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1616968245951689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28700286914471684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1360946460528818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6386840524121231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5145920650613838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9956236787660486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06692998090750116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5041820740070309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.625962581972776, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5044387426507357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.72590360200499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.220334935984256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.168665403955881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5624192176113019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8962339527800685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3409151357441456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17739205214944365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1370187749826009, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01248231516289977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48548807416892764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.430317779067058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6290229082068675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9244437865824829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11379616947974303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6899522207627977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.377721708807449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46607398808362704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32298033323938646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05556547254792088, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.527693128022634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15196512301822138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.811626763231308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8015063425968383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11444695205660832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4002448563307711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21500506665146196, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2057917693266067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7065545998870245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.002430849664733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.492422172152361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.12068400089291, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3523962827180551, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11851797893825772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3522615758569965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29550331186552986, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7457672191235436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11444695205660832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0355574137380563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7436998529372203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4591015936735434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2732220894152657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5145920650613838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9440892718729613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6746241139476064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5041820740070309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26752520722554435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1873954814078015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3409909620128946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4399141180308066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2732220894152657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.677624861790809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1159821302823487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5957122357120102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.152362192161069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.19399033527114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6583710147022113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2453954060195769, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3409909620128946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4211026939818852, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18709773373841676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3941169320154583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8352695745133922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17812320912049062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5692324098459831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5787729561278974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7010047403358937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13762500633511307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14751973546879182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0840445446273808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6081230222935765, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40348736806246605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6307350787638647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2992294035113785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2732220894152657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15163427485172198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5145920650613838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029229237039218425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0478829782696627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.543371426820378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.048506958575268655, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5047590055037308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.443109139425799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9127691082189975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11444695205660832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2731690413400165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4399141180308066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7195434070566481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6168919681788604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5145920650613838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.957557645928024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5041820740070309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3399108017223902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3516694361576719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0232585572975132, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.040565707229324344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.331122602445724e-05, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5145920650613838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8962339527800685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2198421984399268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5171470411407157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4092110036190624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5320099475796803, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4399141180308066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2732220894152657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18571227205160584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1256421564891657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46628898120928186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15154716279730795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8093699047275329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6898670720566784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5041820740070309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6042761943530497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3409909620128946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4399141180308066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2706477547880475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.003969815213437672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.685772083828332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.881903624284192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44822822152376945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8962339527800685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.294727413349422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20229869141148626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.889043871934749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8419028197628895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7059704907447115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5506954068824137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2073221179893485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3894656298077268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26294832205491414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8962339527800685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.262673491117703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6826006864671035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3409909620128946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38670417903107834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.010493697397806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0558433116720067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9436722683536043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2788358608422363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11444695205660832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7578414134948743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.094450622115783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7750929496376839, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839096644599256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0082029592025221, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2732220894152657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0683390614732764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6363954607649879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5145920650613838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9411239860361227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8962339527800685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6978552675124696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6377295701876509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06924223413233088, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37708298774560434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4399141180308066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2732220894152657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24447649220979817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7124396154172953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5145920650613838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.509974379120997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061527535875057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7086918374535647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9964806127746655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7818938378845759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5572398292950929, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.827205757878458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0402472309829927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6703284466383918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32519786987986055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12148955383614263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5235232965394024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.179679344556797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36713227259592357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4836800547670658, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8548148050244111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7422724130168539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0637760956145859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065306191702516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.088860051411406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04411697858553065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05436316134892272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7912860202351932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733301436326405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18084259171513994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19523683950210033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.019751921879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4886369395006292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5637287004755415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4449899610720556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5478114884203165, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8548148050244111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7422724130168539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0637760956145859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065306191702516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.088860051411406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.014285036515549375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05436316134892272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7912860202351932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733301436326405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18084259171513994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19523683950210033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.019751921879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4886369395006292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6118847743344803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4449899610720556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5478114884203165, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5988206344315503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51521988439504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9090924538604153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3259373553454483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1599571108559836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.088860051411406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04411697858553065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21665392524824376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37747543686638096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47668006018052045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733301436326405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8626273380442583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9924903922922996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17771825751015924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4270008218300259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.797462500489311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6209939667523825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.892496882088611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8072231566149256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5478114884203165, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8563201533401141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7005901500259402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8174815631779744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3259373553454483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5217229013188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2049880861972584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21665392524824376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37747543686638096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47668006018052045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.632168920508394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7911789125115968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1397655768544228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39037748822004925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.051665625208472676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3462443136884623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2368381579352044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.892496882088611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46988633637590405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.388814145257968, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8548148050244111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0836014404292142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5308563020861605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0637760956145859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065306191702516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5514493222049048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37114295649997026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7912860202351932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733301436326405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9373078941756942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18084259171513994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18723738040787882, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.019751921879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4886369395006292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2430151044145894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4449899610720556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9524224759472857, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9867518231657453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3759473923064647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0637760956145859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065306191702516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.088860051411406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19965842317121582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05436316134892272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6147042749132872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.530918842332604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4561601322948097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19523683950210033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.019751921879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4886369395006292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5637287004755415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4449899610720556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5478114884203165, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.154169143328462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51521988439504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9090924538604153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189679830153136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1599571108559836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4714355384935156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2049880861972584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.367738902159829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7912860202351932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6981186859706696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32358624843687783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18723738040787882, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.019751921879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29049736339456583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2430151044145894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8025595365356604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.388814145257968, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8563201533401141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51521988439504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0183519412916553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3259373553454483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.160173120521616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2049880861972584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21665392524824376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.986169734810194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47668006018052045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.632168920508394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5396551567294234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39037748822004925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4270008218300259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.236344111513473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2485969986093698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.892496882088611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1913070924339254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7085596267039524, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8548148050244111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7422724130168539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2863408483775792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065306191702516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.088860051411406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823484145458074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5206327305954064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7912860202351932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733301436326405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2866711086023569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19523683950210033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.019751921879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4886369395006292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06099735287077368, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8468084896705418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5478114884203165, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0707088216240812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0836014404292142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3259373553454483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.467119206277123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.283170897912329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0313293320667503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0422187571603532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7912860202351932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733301436326405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6979640818143042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39037748822004925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02445141998033984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3462443136884623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2368381579352044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2430151044145894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4449899610720556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.388814145257968, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8563201533401141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51521988439504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9090924538604153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.208207227031644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1599571108559836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9078343290811028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2049880861972584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21665392524824376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37747543686638096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47668006018052045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.632168920508394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5396551567294234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39037748822004925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6769665714654025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9877890265042177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2368381579352044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2806892693614926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1913070924339254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.40462288178655, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0641577693982516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1681791145043146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0637760956145859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.517071780155205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10974553535967835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04411697858553065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98830011088997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05436316134892272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7912860202351932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733301436326405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1979167236334594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19523683950210033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.019751921879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4886369395006292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5637287004755415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4449899610720556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5478114884203165, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0702930538234483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0177560720082885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9090924538604153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3259373553454483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1599571108559836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.088860051411406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21653092635873955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15612845611905848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37747543686638096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47668006018052045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1185107824557816, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.631416980867848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18084259171513994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19523683950210033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.450680829325625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4886369395006292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.892496882088611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4449899610720556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.388814145257968, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7665407479070633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1080516102618976, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.56096056284708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1841079267637027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8145117623611682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1080516102618976, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24161965910022604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.708884374655256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15771894260477026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7665407479070633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8145117623611682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9915777256812912, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7187142837176227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4481434732096232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7706384273624507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05896604117627164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0214509221499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.273219038544854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.166903967352891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0135074073083095, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5110865571644603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2818413098660495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.196044453113247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8384624767996351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2935935889329138, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24161965910022604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7706384273624507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03914323246575764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5240554122748955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29658079075919264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.125766061665458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2847778945270124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2398394434558867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8707464952041906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7290944473422247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1116436309626003, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3823505141136321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7443444814103937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2173112465007714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6772034582256432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1080516102618976, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24161965910022604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1501709972339177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7620949236459873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48556895597117566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6706506234068124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.653415856446073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.166903967352891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1445451671194784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2818413098660495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7290944473422247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1080516102618976, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23979024969025542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43313971330363016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7706384273624507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0021841342220348947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.614650400118663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.15232008993397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8734151784657642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1445451671194784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.584621698565427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4247779302243526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.174126621537717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21157158097221387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.376868087459267, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24161965910022604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.638604550819696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10659024049028065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.690120802206414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5301401719808757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1841079267637027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3856914657469783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8145117623611682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7802825308585428, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750925355763291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5306568206239299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33579315536738275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.283694960155761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2080449730297036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5671772006618079, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.766180527309887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5018758681151958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1841079267637027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8145117623611682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1080516102618976, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4481434732096232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.215269139547547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0568100919610455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33237001950399386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6000743462032074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7412852682196716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.166903967352891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1445451671194784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.656576222672519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.196044453113247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.485545283466627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2935935889329138, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24161965910022604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49863363584476705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3582219958012742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.038395986738825105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1841079267637027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8145117623611682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.17161946568759, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4566569724992337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2108961466232312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3346481227456355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7706384273624507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29443283475502285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.281095571688418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2847778945270124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.143157547224336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5209837442617907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7161992521289591, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5975534306176336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8145117623611682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08524727521816844, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8246133803058087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45016158123016314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1164450755250435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7706384273624507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7460845385178978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12230688861509598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29658079075919264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.125766061665458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2847778945270124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2398394434558867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.479086476396331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19927884373315785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8707464952041906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7290944473422247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0475812594736194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08524727521816844, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0040125284289904695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6706506234068124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9922724313387996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.381804086153334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.024914630393697568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1445451671194784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.140997349734579, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2344147308811264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.196044453113247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25635775601504307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1897469667101882, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7187142837176227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4481434732096232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6843607978791797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.750467290442679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19744243253466903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0021841342220348947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6706506234068124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.273219038544854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.166903967352891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1445451671194784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2818413098660495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.196044453113247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7290944473422247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43431947522168074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2935935889329138, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9019531787371056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16409373982395603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6423715066767834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29658079075919264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14382232966090716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2398394434558867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19927884373315785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8707464952041906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7665407479070633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1488340560905645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1080516102618976, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16548953533352484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45016158123016314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7706384273624507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2619024509950251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06460952269785386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34709055643478015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.273219038544854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.125766061665458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1445451671194784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5041069072164472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3513709648972831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8707464952041906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22956216854626366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2047416632765815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08524727521816844, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7187142837176227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6213410137758595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.90420331692249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07713182930444615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3609707542656738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29658079075919264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4719920828157922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2847778945270124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.52849951529394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19927884373315785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.415821550007019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7665407479070633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08524727521816844, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13472452345992292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2949061177969901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27591592066058707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7667908795251024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6117016772386261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3297296764274955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639979698199707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.028686186988841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1891306412713079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7665407479070633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3559222890548273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1080516102618976, enabled: true}
species:
  - id: 36
    best_fitness: 10
    last_improved: 37
    created: 29
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8619061278608657, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.145659945405332, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.589822279227641, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1012340816991548, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5419040778548192, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6747810643671783, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.07872785097716295, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.1090431429879413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.42936792898501297, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9733890357863753, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.05458478376512471, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.32266643484239155, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9149749128049288, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.14016666363638702, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4584005960967129, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.684580133400391, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.32680413180022383, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.4262969943612553, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5964411929672323, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.335846114003791, enabled: true}
  - id: 125
    best_fitness: 10
    last_improved: 88
    created: 88
    members: [10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9044040464843106, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.928035560170655, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.22998453435677146, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7603182407745929, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2163464374329807, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8284768009993453, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9668027419156663, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.056074373431487246, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.29296820815309865, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.20546081640195957, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.13594708226239538, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.27791761287966127, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2208911679895535, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.30734585741176357, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7785879734570461, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8747327466502433, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4035611744483778, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5605035386556434, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.31239080062129765, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1017448215931408, enabled: true}
  - id: 133
    best_fitness: 10
    last_improved: 95
    created: 93
    members: [10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5727263882876397, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.521848135603481, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.03674747411701029, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1725890558016967, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.903927514674294, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.03627616652560639, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0942653682031418, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.09914861549292883, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.5672982605253787, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.47525826823137374, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.11444695205660832, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.262887310814553, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4489565656077728, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6567993970797843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9262901976636579, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.24753936031780688, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.30339880192987584, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.598789572986051, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5354279658973222, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25004533279107427, enabled: true}
  - id: 138
    best_fitness: 9.852565777773968
    last_improved: 99
    created: 94
    members: [10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.13581732351068998, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0836014404292142, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.532406250640014, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3259373553454483, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.191391141427594, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1674060319340125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8873383737364179, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.15286141718295876, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.78008422855229, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9393392923615024, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5931851633283112, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6394790936113213, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7893558495220959, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.39037748822004925, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5089567608805025, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.87659583681843, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4830915425677714, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4237397852635658, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.15960959142571945, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.8930959781474326, enabled: true}
  - id: 141
    best_fitness: 10
    last_improved: 98
    created: 96
    members: [10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9984
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.39279511713251986, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8317927263377376, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3839506095179464, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3949428918631641, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.023483018203057426, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.25924970667481895, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.06502556074224453, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6262598298305315, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.273219038544854, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.2587832523957636, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.31463498699499143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9775307814935187, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.520760803251602, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1110966177841948, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.844676469980317, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8707464952041906, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7290944473422247, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.631138862998949, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3843791412236458, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.26680912168681953, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 404
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9885900812370298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14117630345067494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8665641757232858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.126190676957686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022112771272896792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5910948196644505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8273008829134854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8841444547326074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5547978540602458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4177252982300361, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.189794252519625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8017792012848327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8592584232652793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3124322755370539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35528561886255516, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3855346536188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5323021739010907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5545716967961557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2910401499339603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.905534548800385, enabled: true}
history:
  - [0, 2.0540035624625466, 0.020611678803750245, 0.20436452594904708, 0, 0, 3, 6, 20, 0]
  - [1, 8.375803246125079, 0.13884879163495215, 0.8695791551299614, 0, 159, 8, 6, 20, 0]
  - [2, 8.375803246125079, 0.18808202262091836, 0.910409985294216, 0, 200, 7, 6, 20, 0]
  - [3, 8.375803246125079, 0.44939987228771683, 1.2503252624850818, 0, 302, 4, 6, 20, 0]
  - [4, 10, 0.5782948670526512, 1.6943297552517282, 0, 404, 6, 6, 20, 0]
  - [5, 10, 1.0146381554488137, 2.1959543578410683, 0, 500, 5, 6, 20, 0]
  - [6, 10, 1.1043068946647074, 2.210865890525358, 0, 631, 4, 6, 20, 0]
  - [7, 10, 1.056119705456982, 2.246845132842193, 0, 700, 6, 6, 20, 0]
  - [8, 10, 0.8846712152296496, 2.5105268324186865, 0, 813, 10, 6, 20.01, 0.01]
  - [9, 10, 1.0774082322178, 2.4310857054066375, 0, 958, 6, 6, 20.01, 0.01]
  - [10, 10, 1.0022706594087796, 2.384115102189763, 0, 1043, 7, 6, 20, 0]
  - [11, 10, 0.9221803720112272, 2.2877136106161036, 0, 1138, 6, 6, 20, 0]
  - [12, 10, 1.4498948631091255, 2.61215001890107, 0, 1216, 4, 6, 20, 0]
  - [13, 10, 1.72060249655736, 2.916376244663938, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 1.46422584972208, 2.597439391497948, 0, 1400, 4, 6, 20, 0]
  - [15, 10, 1.1361593547345503, 2.1917552170215777, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 1.4741281517044929, 2.454833100423595, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.5897790714183568, 2.5594300635434704, 0, 1700, 6, 6, 20, 0]
  - [18, 10, 1.6780480649175191, 2.4319052235185397, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 1.9805719776662734, 3.0529064447029572, 0, 1900, 6, 6, 20, 0]
  - [20, 10, 2.0025486253332723, 2.9753357988429756, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.4885002695058194, 2.595173803598694, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 1.8210250488385051, 2.847445239100258, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.8515305141574374, 2.7184546099810705, 0, 2300, 7, 6, 20.01, 0.01]
  - [24, 10, 1.9473815612261105, 3.022228414942903, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 2.529938326837593, 3.202423186426396, 0, 2500, 8, 6, 20, 0]
  - [26, 10, 1.9491488615806372, 3.136902413923858, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 2.24259927812224, 3.059866680440976, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.8701947894660593, 3.1920783125100973, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.7362805474038254, 3.1765545197222265, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.481017119399424, 2.680269059310307, 0, 3000, 8, 6, 20, 0]
  - [31, 10, 1.8114738119326077, 2.710611473933433, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 1.746087765676347, 2.7780853613658287, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.641759882739707, 2.782737382507941, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 2.036161030534741, 2.9263871657084235, 0, 3400, 8, 6, 20.01, 0.01]
  - [35, 10, 1.1813155467941925, 2.2547553222417998, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 2.0495183340912275, 2.715236973222241, 0, 3600, 10, 6, 20, 0]
  - [37, 10, 1.4182058602912349, 2.4536691048141566, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 1.9253065203865671, 2.729049618800196, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 1.887065989837065, 2.6452828898105425, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.5190816384881611, 2.6566947505228025, 0, 4014, 9, 6, 20, 0]
  - [41, 10, 2.3040476229099465, 2.854837999425777, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 1.3976998322330778, 2.5641912507571414, 0, 4200, 11, 6, 20, 0]
  - [43, 10, 2.0704459133892743, 2.7300060946715785, 0, 4334, 8, 6, 20, 0]
  - [44, 10, 1.8035377455065826, 2.6458630772884635, 0, 4414, 9, 6, 20, 0]
  - [45, 10, 1.692583870480452, 2.634440694594001, 0, 4514, 8, 6, 20, 0]
  - [46, 10, 1.3067151929257361, 2.5122139647315143, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.2352638323110654, 2.4986439385266976, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.0362008392549173, 2.3715002770439364, 0, 4800, 10, 6, 20, 0]
  - [49, 10, 1.3813537869246333, 2.6383656425122775, 0, 4900, 11, 6, 20, 0]
  - [50, 10, 1.5459650659418063, 2.7772190183006504, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 1.3878002305036552, 2.4624113354696004, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 1.4904972536785428, 2.59936678052442, 0, 5200, 9, 6, 20, 0]
  - [53, 10, 1.828243513363671, 2.8564517099631725, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 1.2837291241668591, 2.630895519276708, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 1.6102578802721041, 2.645505540872031, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 1.4155518585474065, 2.5306579773356104, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 1.718432178285136, 2.7497247864346868, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 1.400015300875277, 2.5707591954371787, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 1.3414577454594596, 2.4876649674109537, 0, 5900, 9, 6, 20, 0]
  - [60, 10, 1.7338492367369154, 2.763662866144955, 0, 6000, 10, 6, 20, 0]
  - [61, 10, 2.083026942401701, 2.9927290291733386, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 1.9899963853560987, 2.9415012132858487, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 1.9867899844986983, 3.167693746740409, 0, 6300, 7, 6, 20.01, 0.01]
  - [64, 10, 1.9805638520765836, 3.18375510527519, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.8173561094079693, 3.0235422393052955, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 2.13240470284946, 2.971682804317307, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 1.9910248486107898, 3.164519937588132, 0, 6700, 6, 6, 20, 0]
  - [68, 10, 1.584803580375478, 2.9005933131880197, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 1.3761949870536059, 2.703985304827631, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.9180645311453797, 2.946927839675881, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 2.5157125550632853, 3.4715220688835084, 0, 7100, 5, 6, 20, 0]
  - [72, 10, 1.6755528548008862, 2.8663575426646055, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 1.5289350027433426, 2.8056627322508314, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.627923863524783, 2.7696558105495694, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.4690661761906685, 2.743883136715769, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 1.6208845710688673, 2.943107363770311, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 1.6202567240945538, 2.901822471367783, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 2.043116421807005, 3.1390887802522074, 0, 7800, 9, 6, 20.01, 0.01]
  - [79, 10, 2.4634322572693277, 3.557080245236793, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 1.9781878087827685, 2.8587477331660347, 0, 8000, 6, 6, 20.01, 0.01]
  - [81, 10, 1.5765875012942836, 2.7303833570078284, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 2.5087152522777356, 3.60222068121156, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 2.378748547021173, 3.43234033396847, 0, 8300, 6, 6, 20.01, 0.01]
  - [84, 10, 2.4203775648424948, 3.240863862142462, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 1.8216182796764138, 2.868968336352288, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 2.4011473885075443, 3.2782149497212894, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 2.120970789474459, 3.179265121286657, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.862634892247401, 3.591302381988103, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 2.2137406997733233, 3.276182187549394, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 2.8888801971018814, 3.523199307073567, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 1.8860418811634283, 2.97965378714627, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 2.2925208740307057, 3.2887261997852293, 0, 9200, 9, 6, 20, 0]
  - [93, 10, 2.8308524876354766, 3.709200333270135, 0, 9300, 12, 6, 20, 0]
  - [94, 10, 2.215227321919939, 3.371482438305939, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 2.7049053405167967, 3.7065536378900314, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.013855307408857, 3.1465016350485864, 0, 9600, 11, 6, 20, 0]
  - [97, 10, 2.4639345544993843, 3.51463641548025, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 2.7379206648975134, 3.3861251858347394, 0, 9800, 7, 6, 20, 0]
  - [99, 10, 2.2875566321590997, 3.309751028312388, 0, 9900, 8, 6, 20, 0]
# checksum d01af9a9be26d876
