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
  target_species: 5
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

rng: 2377514528875653445 14555415870434417125 5516844740676302569 16614222420578349945 13550121547251715786 16702179788920653861 8476187448276311923 3570241376970955899 811687312818880906 7831891854009921825 15749857279204395507 8099530570133132430 16265965066693633060 4961231203535715654 5151023459983041709 2433414691999870881 4423667115958880504 3273596959709723175 20148565679413328 15954688027766960357 16156991237968574413 559262467629968510 8450638413710059625 6191639321044984098 16634876810590274878 8457427982227059057 3809531265667657451 1777760619099897459 14026106110158018664 3948976578470017358 3881098116346698976 14572545116402287606 18030921199421583671 8236970601650864853 12480862232076382393 5526289548722122915 7382443062487625912 1726417255022455969 18042896839520703908 9771155089335500057 6993853711723676083 11902419559248012675 10690719869430349280 3763449078235904811 6157151348070913197 5714079121959750413 15661723520823322408 9653035109016671548 8538659233084573372 4217530398104305779 16599405659801462273 17121616908283108806 3691275622145762450 5009845928535499841 11218641310716806659 6607694999194725122 3176266660286283539 6814365313231732697 10003420613397506675 17136417224084116398 3313935861689136756 72582621948883267 1918532439063173896 17506436738859577150 3822773707119460344 9239498072195353122 18326717345896608150 3524075562974669864 15903320066718560271 7210129848287659482 12662683660258920664 16095855411187819607 12815919780091856231 12575515035197958766 4553818759576375004 7757089900429710617 1676900437671033160 15170162514305621079 17508517296394321006 330014052297044853 9602201349568854559 3321786996556582435 1511861458118782595 13148080762327819084 1460502237691741556 6144260352376068469 10710746807459657288 2060296581669665265 12495970165639891829 9036068484523982024 10879793338697967573 1628880480239336509 1276439482946760850 9435704874196341077 12183295316440496237 17610931044267613405 17758025382162423891 17891541126452352912 18370806148729148011 4452915415043216565 12835280909090309328 6227028888754980378 2533016481550591404 15627276913047154562 3173386228795315568 6532012912676468396 16057558355164071721 6290233806037481625 12135772981444480668 8300694902549404373 4835871505223336539 2603692147603898640 10401103034755215943 13785710912101776519 1489971864647542944 14923439440069388041 10543650204154146863 6809758297824141002 8283408776833236669 8919205797494188396 13093013161539305008 9000062904867964127 17240164604293720744 4337959291072950663 10849912956215228572 4186103088764173904 2114064003424022514 706634338564445580 6374702144022353098 16559532637259579403 12588894245605396105 17538163650257437349 5515911402138717422 6873632056115004449 7842176989765932635 12589118935762667655 11699762952713441652 9158195667137123951 16212815540321057708 2403443113430056897 11323739884203030066 6646809811113196290 11825942170914494896 12254460821805309146 3970730606341101735 13757106048543178446 15513522145325401855 3239081045351992808 4788444400452276223 9778874597514601177 7585411067600643600 6387080909794755710 76242037316601431 15900398114290986741 2182137186911516599 11901252123586020655 17670077915227856427 903834034406093282 5039771331059920427 674016563962068126 4625739560467144667 13994059679045911901 4691199951649945208 13772324115968462757 13064662173711359382 5210247882232838513 724137522048258739 1334332631139328825 8223837579298445939 14188239848233256199 1228765285791219923 8905691513499954576 224589252232178142 13076462696331598551 9359273382308378869 14590887454405705560 5370278230307251023 15734342468010859604 17016225405314581092 17719722537098288662 12551925856079651241 3904897357892160352 7713866250567568989 245920057952085344 15821334778973253261 9226727079697791369 1034600301777986349 13459960214816283651 2534053089849559141 15255638081823364326 16970805246424816057 2212083122332552917 9081746889623566274 13015552144514491094 10032777000415481815 5000830881541468981 8332991377799985479 5057009750751038814 9519017117536030587 17700637011120469916 10105434981757484974 2139229350903684483 2409195645423912355 14562388318242811585 4205326985955712588 2492304363539916489 6095669234795853925 7113249905192404324 10897381197250969151 2069791258366297885 1907830737395001648 17531188881658895105 11063881180182649961 2001700174731570191 14719326941959177415 6121236095355075459 9233188441884348748 3152761824253894260 2350371131987226337 2897160752007500971 17900827727334422689 10513494977859434067 6091037011129835094 5347395086620076796 12359233388728951070 8233235178136398082 9668492168157967457 1702637539570568735 2087154803898424936 14292201801620550875 13905038360082868770 6319733207711818770 5735664994939279201 1056456180916675985 17924505391863614974 11295015540363109237 15079969340817375192 5391064106913219422 9737891105627993583 17883037754728298432 809279932550012362 6830840121276578045 13165099920114889785 7484803795198276402 5774591274600998884 12606025348533744017 747291180292152323 6371707663699573714 10514335749970710033 16240758051124189318 830104412422906538 1978398129778541656 14996653425289913467 6209510596982484043 16116910423772695304 11034116977557248301 3293328488231898632 18353650710508766035 7458414384243541768 9640356174826305174 8350368397850743535 4986763760722330214 5531718164719534186 491423614207099665 11700852902881669561 13517036850266511633 9301746995277893377 9360744212966231243 13266989328041981297 3030471972529080345 12540786952467468822 7762156241932454172 5369459212179193044 2197106864749294693 3955770100963316406 2869298851128184654 2857996147147816217 8505852953664661568 17247312690188383454 11583800280615561685 9189152030109877624 9022345272621193150 9362922898227901766 13972188519092495126 414469754307535621 9627448233508612163 10815716644707784655 12862229508484292561 13808184259453356919 13254154697747887364 12926685958552503845 7931989465786662456 8717876781561512666 10222422994224268756 5692117324588389758 16648115056197288013 15732654865235701109 4301568875100887064 5725075067726622798 17243291341852319649 13352563629272033439 9602065258866419353 9977350208931008283 9357240586292630679 13283070844714494935 1275979807028570834 6386664391246815080 3519883088230999410 3895486630822438029 11901509557022229179 16228778764485747556 6683906531452782692 227
next_genome_id: 10100
next_species_id: 107
threshold: 4.200000000000001
innovations:
  next_node: 15
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 14, 24], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 12, 20], [4, 13, 22], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21], [13, 5, 23], [14, 6, 25]]
  splits: [[0, 5, 7], [0, 6, 14], [1, 5, 11], [2, 5, 8], [2, 6, 9], [3, 5, 10], [4, 5, 13], [4, 6, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3377536577737579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41525604592539045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2033412236209713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09735606105828444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08335927674502974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.612428645962172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1767167511112926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.121084559049954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3197638393027717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.491723155700583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008226159464883143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.686494302748556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9189665137199764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3234507294487816, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47820407523829256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3197638393027717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.634482692127765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47826670004628424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.744724720087621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15265238490754207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5151258987912868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21935305224444873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9213402460475295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34142812963393265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.111374273849615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9890229463499697, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.371833488042025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.684562129500799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5979978920768977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.08991652768869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.491723155700583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2582793809223514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.485890973694659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.464286378918282, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.888029663326154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5151258987912868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.684562129500799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5979978920768977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6506937835600257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05634787131824748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.384894114554797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.535015866890447, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6571185755538347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020754023273043543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1784956433644831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.111374273849615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7171655687945109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5979063090656467, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6659027735506806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9443614214821263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.954560374808554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5979978920768977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0566687515161406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6630197717344267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482837670159523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.915268664702066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013378002174628922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4571847138227276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5979978920768977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9213402460475295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15852535694485098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.111374273849615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8824754929913103, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16452440153438896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7240052202985843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481770661204868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46438175373699164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34694070056415743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15611063980632095, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0110045800178487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.954560374808554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5979978920768977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3453858408046633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.915268664702066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5158719789580374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7092072087624834, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5716067398461113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.629836926637272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21935305224444873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9213402460475295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02264340621031735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.111374273849615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9890229463499697, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3159974683039871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5986135424187888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5552165317944096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8346144031641058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7774251400097447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.860942042787741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.532885963626552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43253164413633716, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0351675304913692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5151258987912868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.684562129500799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8608040790420559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0522887627417494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.111374273849615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7525647492798627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.464286378918282, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5151258987912868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.476871726246931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0152854423453175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6384853336669991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.7307893090430815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5158719789580374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30362746626997006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.842250068801196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636941285374276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09735606105828444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482837670159523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.744724720087621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15265238490754207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5116917261301275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6155630677985573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9875103026719225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1410077581160808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6506937835600257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05634787131824748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9386781622393235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.7093231796547395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.019903559145184158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40438217585073616, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5807811340326994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5986135424187888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5552165317944096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8346144031641058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08896959984610975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.860942042787741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7705297005188663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12130810377082202, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9716055134572816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6155630677985573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.200765096154164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8336880582143815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.21389627483974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05634787131824748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4093414548630676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4467483067145385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40438217585073616, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0021635311403243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2722091676223233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7874176560074225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.08991652768869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2171365370818155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2316663506698486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.1954189046706425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5707521545774081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37773566468549963, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4150040195439618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2603028690799448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1668961832584193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9476649289426249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8483585853398395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0555170251595876, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3159974683039871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41525604592539045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8797307547951418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8346144031641058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08335927674502974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.860942042787741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7705297005188663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3377536577737579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24649190841238444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.812284987185905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9741860812815918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09735606105828444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7879289951169959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.088067302691506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04787419268803128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8990633822039918, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19465078509898492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1931071637846011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4150040195439618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6948248493819547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33406676822127107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.338660073801539, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3159974683039871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5986135424187888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7874176560074225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1737090664478576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5844364370091255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43831469296040637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07768128544959196, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5116917261301275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6155630677985573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41475320987173275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.08991652768869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05634787131824748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5312842139192993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.7093231796547395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4467483067145385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40438217585073616, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6659027735506806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.200765096154164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7874176560074225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.761362880291078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9957775543085838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.109600577205398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5707521545774081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7663602951817404, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.939766020853865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4150040195439618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27382408457872476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482837670159523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.915268664702066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5158719789580374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9085757651633692, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6659027735506806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5986135424187888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2722091676223233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5979978920768977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29203724358985245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5243993703952524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.677249735276401, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6601389179370954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4997260170712912, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9711172278545696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41525604592539045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3197638393027717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3326877659509801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9476649289426249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.612428645962172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3994680913115748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.794685117371876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39823993916238076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45477265514887943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6709764246717522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9950027238202198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09735606105828444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7879289951169959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.612428645962172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15265238490754207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1929755910642534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.795382297628665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4150040195439618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2171365370818155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482837670159523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013378002174628922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19465078509898492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3197638393027717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8234531280439054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6948248493819547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013378002174628922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3234507294487816, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3377536577737579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1931071637846011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4150040195439618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6948248493819547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.744724720087621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10163820343462918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7763004186937837, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3159974683039871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.857938365196456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5552165317944096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8346144031641058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9782129957494041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.860942042787741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8166133479531265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5742755711004393, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3197638393027717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05634787131824748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3953758406132626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9189665137199764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3234507294487816, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5022557257855367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6571185755538347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7407874570927558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3798311661975844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9476649289426249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.7093231796547395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40438217585073616, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6571185755538347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5979978920768977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9213402460475295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24670978860323442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.111374273849615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6937775651277529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2061775204064622, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1255023853022943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5151258987912868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.684562129500799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17715621682339006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3051656122362028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.491723155700583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.306721513083949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3510588700249449, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.028091647847457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5151258987912868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.853028671136754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21254332506113624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.036347519359782976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.131657496655734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9910888738656924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.676003722159075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9890229463499697, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2187551975653323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2786171664146053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47820407523829256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636941285374276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09735606105828444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.744724720087621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1509624001079497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07408486424555272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39823993916238076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47820407523829256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636941285374276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.022060991782067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.873278906835181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5707521545774081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0126444570374522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7926171293604962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47820407523829256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.636941285374276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02423326585334598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3461853711488745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.781667747081647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15265238490754207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47820407523829256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3197638393027717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05310197046729591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7510070237707323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.744724720087621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9480174433425869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15420107955015655, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07408486424555272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1755474914763013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7874176560074225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2171365370818155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.805550839635795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.32034745213975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5707521545774081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306188405224006, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5151258987912868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4426786978644098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5433848579883824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02264340621031735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5521193592727527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9890229463499697, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.261585869361494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.476871726246931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09814409453143613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4826755108344245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.443453784857643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5158719789580374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.371833488042025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19080503000962223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4354507040222875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.08991652768869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29203724358985245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7686069461577669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.027142294262057116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.104581280636696, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07408486424555272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3507764160195053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6719244656873229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8891283950304414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09814409453143613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9957775543085838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.906999544998761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5158719789580374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306188405224006, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5116917261301275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2937588413163277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0978228998445798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6948248493819547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9476649289426249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6647430507273568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15611063980632095, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5116917261301275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0741040618490418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481770661204868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0978228998445798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6948248493819547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9476649289426249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6647430507273568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15611063980632095, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5986135424187888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.067639268988371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4150040195439618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3801971783784448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3453858408046633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482837670159523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8486221542188845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3636973784142814, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2301549252290083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8995171550987628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21391635934751296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481770661204868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0978228998445798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7459207660526456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.744724720087621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15265238490754207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07408486424555272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8071186758962059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.573330881218226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9710583397213051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5574567746803966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43831469296040637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36132080016894724, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7240052202985843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3481770661204868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9019375393495668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46438175373699164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1041037777422189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15611063980632095, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5116917261301275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6155630677985573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3965918261382614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.08991652768869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05634787131824748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1254917968386609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.827297954342234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.875000756446449, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0577496322514366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.954560374808554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4150040195439618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.516361788484363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.528499773142239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9417662173433186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.915268664702066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013378002174628922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1404678267907076, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3159974683039871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7240052202985843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5552165317944096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9236867504982489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8346144031641058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7774251400097447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.164047887249437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7705297005188663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4288295109446927, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.954560374808554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04065705690683785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.516361788484363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3453858408046633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2482837670159523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.915268664702066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013378002174628922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6503162726130558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.023302001098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.476871726246931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09814409453143613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.266099599948093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5839528988303121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3377536577737579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41525604592539045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2149564336228682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10209821346783254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7879289951169959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.612428645962172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5116917261301275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6155630677985573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3965918261382614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09735606105828444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7492802610251355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.612428645962172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014152089310115745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07408486424555272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41525604592539045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.386853087224025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7884548407542213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4978914102650658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29536238577310586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5989403970634958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.612428645962172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05060297608850228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05002788917210432, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2984891249471311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1898159810083357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.322854521372913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4789532719492281, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9027568225549886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6862760361094176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10202462018086256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.320739795469971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4096808683433772, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6193642371341403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39674254330541525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20015417967094012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2875380696780616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2828432957445743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876491309819278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.853152443730134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.056988417099416266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17155674847859936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.221694773638455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.143451628811271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5032205400393728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7904676040881808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6006005112076258, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7343893270757011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21363788716639776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2169099678167794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.941145150334342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32153881011001806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8055054981884568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4535524611336754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.475358251432833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6915593860114853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17343089620730356, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6131296917027771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9492936283248985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27411734501060264, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1051731420163102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06693717744433958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4013225531301117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9853113145240788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0632229237728976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7434224151342778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40842247999124237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.036256858606431054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9203347052875042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46934764862929823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1608564192446145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4719769410551349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0056073615634675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1997240437626968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2855497095571203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6881402232334932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7537442164132524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3932238131935573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.823812862861485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9385420865825178, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22057033188298503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.035339894677130945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2145890333856024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12421514986218585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7535357793479762, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5458285610578151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2595791123342253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9061903486777669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.557971122385864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7578477708812188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2134925005605564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11814881098113078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.457141239943889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6851046578856664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7712097503092874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28052489067177705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14501782515428663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4377201759452558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4344470221342875, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.467313508256866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07016530299854384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8453712840154664, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9801108590684577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15532029145045767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00648480585542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.847338370414492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.342047385704893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19000733072913079, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3715407705258214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3683571418512963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11190807200657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13883682240186968, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34881662411656333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25954254065158056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.318912041931318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3353409113615884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.596519150623361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.648894803974637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974860348069211, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7191776029101755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [10000, 10001, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9926
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3197723433201407, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6735797775615381, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.1660019119957474, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7549374307020877, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9416135420126528, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.05634787131824748, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7657805420623016, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 5.053074398896979, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3934260550708216, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2744530134796248, enabled: true}
  - id: 98
    best_fitness: 10
    last_improved: 93
    created: 91
    members: [10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9994
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.037924476632780646, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3791108687944997, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.858414399801905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7912620528084904, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9838656444882364, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2542424477596836, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.39815892200478054, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4899718570738223, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5642309766459777, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7008221163702939, enabled: true}
  - id: 106
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10030, 10040, 10041, 10042]
    representative:
      id: 10002
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9931067280573742, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2391384510951642, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.47820407523829256, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3197638393027717, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.634482692127765, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.47826670004628424, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.07415574876391326, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 5.744724720087621, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.15265238490754207, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.75700742854499, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 512
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9906908328999202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6653119457902572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06667199891234166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3982820024606255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6629555974498382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44539498812584133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12813019285684302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6414224212192776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6383964324609978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: true}
history:
  - [0, 0.6878651484958556, 0.0068786514849585555, 0.06844171811768554, 0, 66, 1, 5.7, 10, 0]
  - [1, 5.710736051826758, 0.23169011596045383, 0.9483556925761042, 0, 173, 1, 5.4, 10, 0]
  - [2, 6.33026139891663, 0.5990820877730034, 1.352731099281313, 0, 203, 1, 5.1000000000000005, 10, 0]
  - [3, 8.807921363442777, 1.1466437567787304, 1.8311032026484022, 0, 304, 1, 4.800000000000001, 10, 0]
  - [4, 8.807921363442777, 1.2872256339478005, 1.9180974579771108, 0, 400, 1, 4.500000000000001, 10, 0]
  - [5, 10, 1.6068009856407206, 2.376567388779178, 0, 512, 3, 4.200000000000001, 10, 0]
  - [6, 10, 3.384440569668018, 3.354456453528091, 0, 600, 3, 3.9000000000000012, 10, 0]
  - [7, 10, 3.088412519033777, 3.2035183140327885, 0, 700, 1, 3.6000000000000014, 10.01, 0.01]
  - [8, 10, 2.9963012094692925, 3.181101081105959, 0, 800, 2, 3.3000000000000016, 10, 0]
  - [9, 10, 2.0060436738940193, 2.713798473179729, 0, 900, 4, 3.0000000000000018, 10, 0]
  - [10, 10, 2.2933563775944608, 3.1253988348901713, 0, 1000, 5, 3.0000000000000018, 10, 0]
  - [11, 10, 2.772507601259651, 3.137122599982731, 0, 1100, 9, 3.3000000000000016, 10, 0]
  - [12, 10, 2.7547345929056752, 2.8246106875157926, 0, 1200, 6, 3.6000000000000014, 10, 0]
  - [13, 10, 3.2938965634678903, 3.493580802683773, 0, 1300, 6, 3.9000000000000012, 10.01, 0.01]
  - [14, 10, 3.0683839091080887, 3.4042920373587173, 0, 1400, 4, 3.6000000000000014, 10, 0]
  - [15, 10, 3.021937986315399, 3.526128850745145, 0, 1500, 7, 3.9000000000000012, 10.01, 0.01]
  - [16, 10, 3.364964174305346, 3.3314157643883657, 0, 1600, 6, 4.200000000000001, 10, 0]
  - [17, 10, 3.3685783361637136, 3.404378736423105, 0, 1700, 7, 4.500000000000001, 10.01, 0.01]
  - [18, 10, 3.5042155261942494, 3.3759408362111065, 0, 1800, 8, 4.800000000000001, 10, 0]
  - [19, 10, 3.6496373215856592, 3.682698099318842, 0, 1900, 5, 4.800000000000001, 10, 0]
  - [20, 10, 2.868726137970336, 3.1467996007951364, 0, 2000, 4, 4.500000000000001, 10.01, 0.01]
  - [21, 10, 3.261247654647852, 3.202824675565062, 0, 2100, 5, 4.500000000000001, 10, 0]
  - [22, 10, 3.1423052805666982, 3.4187131112607396, 0, 2200, 5, 4.500000000000001, 10, 0]
  - [23, 10, 3.928110566687438, 3.633578725383621, 0, 2300, 4, 4.200000000000001, 10, 0]
  - [24, 10, 3.218718087691633, 3.536580515977053, 0, 2400, 4, 3.9000000000000012, 10, 0]
  - [25, 10, 3.4414948209360277, 3.6071041112192175, 0, 2500, 4, 3.6000000000000014, 10, 0]
  - [26, 10, 2.7167925232436776, 3.0974736436657375, 0, 2600, 5, 3.6000000000000014, 10, 0]
  - [27, 10, 3.0518809092408263, 3.2025174116818254, 0, 2700, 5, 3.6000000000000014, 10, 0]
  - [28, 10, 2.967522235935732, 3.14622320538588, 0, 2800, 8, 3.9000000000000012, 10.01, 0.01]
  - [29, 10, 2.9949412124695924, 2.890345770036956, 0, 2922, 8, 4.200000000000001, 10.01, 0.01]
  - [30, 10, 3.0112413818791803, 3.071263695115292, 0, 3014, 6, 4.500000000000001, 10, 0]
  - [31, 10, 3.2574620103657264, 3.4592136118625443, 0, 3100, 5, 4.500000000000001, 10, 0]
  - [32, 10, 3.0183774044501246, 3.177292727861829, 0, 3200, 4, 4.200000000000001, 10, 0]
  - [33, 10, 2.7904353271990634, 3.2752727679141618, 0, 3300, 8, 4.500000000000001, 10, 0]
  - [34, 10, 2.631104273103794, 2.8344124130672257, 0, 3400, 8, 4.800000000000001, 10, 0]
  - [35, 10, 3.1218729511849426, 3.2932793745423647, 0, 3500, 4, 4.500000000000001, 10, 0]
  - [36, 10, 3.3833235804740216, 3.4957609274703434, 0, 3600, 6, 4.800000000000001, 10, 0]
  - [37, 10, 2.6413322954752316, 3.0545889486910176, 0, 3700, 5, 4.800000000000001, 10, 0]
  - [38, 10, 2.6136248151807435, 2.9063048665152564, 0, 3800, 4, 4.500000000000001, 10, 0]
  - [39, 10, 2.842825147759062, 2.9779799565640532, 0, 3900, 3, 4.200000000000001, 10, 0]
  - [40, 10, 2.94571460036827, 3.3050254927985963, 0, 4000, 4, 3.9000000000000012, 10, 0]
  - [41, 10, 2.687227068952427, 2.917810921291622, 0, 4100, 4, 3.6000000000000014, 10, 0]
  - [42, 10, 3.6996234742283094, 3.4579620631845556, 0, 4200, 5, 3.6000000000000014, 10, 0]
  - [43, 10, 3.231080076806775, 3.412307953546756, 0, 4300, 6, 3.9000000000000012, 10, 0]
  - [44, 10, 2.8191281103203765, 3.184700261675654, 0, 4400, 6, 4.200000000000001, 10, 0]
  - [45, 10, 2.369424821873382, 2.825845210524498, 0, 4500, 4, 3.9000000000000012, 10, 0]
  - [46, 10, 2.4989781423504684, 3.109362664177379, 0, 4600, 6, 4.200000000000001, 10, 0]
  - [47, 10, 2.7972289773627534, 3.178264482021541, 0, 4700, 4, 3.9000000000000012, 10, 0]
  - [48, 10, 2.6649858177636547, 3.078051514527757, 0, 4800, 9, 4.200000000000001, 10, 0]
  - [49, 10, 2.692857540650975, 3.227268102286548, 0, 4900, 8, 4.500000000000001, 10.01, 0.01]
  - [50, 10, 3.1476181752930357, 3.1548121886327842, 0, 5000, 4, 4.200000000000001, 10, 0]
  - [51, 10, 2.0294583936519492, 2.7214661381010923, 0, 5100, 6, 4.500000000000001, 10, 0]
  - [52, 10, 2.770378847767461, 3.101593372515794, 0, 5200, 6, 4.800000000000001, 10.01, 0.01]
  - [53, 10, 2.7472826407581823, 3.257847168894108, 0, 5300, 6, 5.1000000000000005, 10, 0]
  - [54, 10, 3.4917687131968593, 3.509641467706963, 0, 5400, 5, 5.1000000000000005, 10, 0]
  - [55, 10, 3.344349499114535, 3.59639397477998, 0, 5500, 6, 5.4, 10, 0]
  - [56, 10, 3.4352752557745436, 3.5177499438109474, 0, 5600, 5, 5.4, 10, 0]
  - [57, 10, 3.06348556256996, 3.5241242887838213, 0, 5700, 4, 5.1000000000000005, 10, 0]
  - [58, 10, 3.305620933103892, 3.5171237356407032, 0, 5800, 4, 4.800000000000001, 10, 0]
  - [59, 10, 3.29561096546958, 3.435961622706848, 0, 5900, 5, 4.800000000000001, 10, 0]
  - [60, 10, 2.8706944442680116, 3.587839087406341, 0, 6000, 6, 5.1000000000000005, 10, 0]
  - [61, 10, 3.7008272811737366, 3.9068825462492884, 0, 6100, 4, 4.800000000000001, 10, 0]
  - [62, 10, 3.3076056982126336, 3.5534786484826775, 0, 6200, 5, 4.800000000000001, 10, 0]
  - [63, 10, 2.636188139702213, 3.1920592001643566, 0, 6300, 5, 4.800000000000001, 10, 0]
  - [64, 10, 3.37593645528799, 3.8746461249242725, 0, 6400, 3, 4.500000000000001, 10, 0]
  - [65, 10, 3.6395980784191533, 3.542380395364229, 0, 6500, 3, 4.200000000000001, 10, 0]
  - [66, 10, 3.0054914856674304, 3.4761721710174407, 0, 6600, 2, 3.9000000000000012, 10.01, 0.01]
  - [67, 10, 3.589922457060572, 3.85037052574493, 0, 6700, 4, 3.6000000000000014, 9.99, 0.02]
  - [68, 10, 3.937578292420536, 3.7763388505141955, 0, 6800, 4, 3.3000000000000016, 10, 0]
  - [69, 10, 4.947291127880382, 4.034936849525819, 0, 6900, 5, 3.3000000000000016, 10, 0]
  - [70, 10, 4.309513871043381, 4.11272764988409, 0, 7000, 6, 3.6000000000000014, 10.01, 0.01]
  - [71, 10, 3.8499421933658993, 3.8930251115408985, 0, 7100, 4, 3.3000000000000016, 10, 0]
  - [72, 10, 3.93903119474666, 4.049692806093941, 0, 7200, 6, 3.6000000000000014, 10, 0]
  - [73, 10, 3.9129302048392924, 3.8771577964095982, 0, 7300, 4, 3.3000000000000016, 10, 0]
  - [74, 10, 4.323452107788091, 3.8878796678427, 0, 7400, 4, 3.0000000000000018, 10, 0]
  - [75, 10, 2.985600728927244, 3.641588019537576, 0, 7500, 8, 3.3000000000000016, 10, 0]
  - [76, 10, 3.0005785931597826, 3.666836518410393, 0, 7600, 7, 3.6000000000000014, 10, 0]
  - [77, 10, 4.145301695305468, 4.22972521029601, 0, 7700, 6, 3.9000000000000012, 10, 0]
  - [78, 10, 4.184856866170046, 4.143827044200978, 0, 7800, 5, 3.9000000000000012, 10, 0]
  - [79, 10, 3.955264106157279, 3.9886929732695178, 0, 7900, 6, 4.200000000000001, 10, 0]
  - [80, 10, 3.6328237126427796, 3.8081126820862985, 0, 8000, 4, 3.9000000000000012, 10, 0]
  - [81, 10, 3.8719429726624357, 3.947281063711531, 0, 8100, 6, 4.200000000000001, 10, 0]
  - [82, 10, 3.680622277060993, 3.9140187582829666, 0, 8200, 5, 4.200000000000001, 10, 0]
  - [83, 10, 4.06671847498955, 3.9040351118745518, 0, 8300, 3, 3.9000000000000012, 10, 0]
  - [84, 10, 4.177735587503431, 3.9998094998852776, 0, 8400, 5, 3.9000000000000012, 10, 0]
  - [85, 10, 3.4967662020068873, 4.074956650629793, 0, 8500, 4, 3.6000000000000014, 10, 0]
  - [86, 10, 3.245242995462502, 3.826924824853335, 0, 8600, 6, 3.9000000000000012, 10, 0]
  - [87, 10, 3.0209154583182563, 3.7569262843854903, 0, 8700, 6, 4.200000000000001, 10, 0]
  - [88, 10, 3.9133546850516283, 3.7459497891489466, 0, 8800, 5, 4.200000000000001, 10, 0]
  - [89, 10, 3.3110502432435553, 3.9189210688712195, 0, 8900, 5, 4.200000000000001, 10, 0]
  - [90, 10, 3.0142002858498795, 3.680903139642454, 0, 9000, 5, 4.200000000000001, 10, 0]
  - [91, 10, 3.7165892754262995, 3.7761338892209277, 0, 9100, 5, 4.200000000000001, 10, 0]
  - [92, 10, 4.070977975672497, 3.682132172364492, 0, 9200, 6, 4.500000000000001, 10.01, 0.01]
  - [93, 10, 3.4584725213947514, 3.9126623246526426, 0, 9300, 7, 4.800000000000001, 10, 0]
  - [94, 10, 3.7650015392622564, 3.893442033571607, 0, 9400, 5, 4.800000000000001, 10, 0]
  - [95, 10, 4.332253790292775, 4.177250699351473, 0, 9500, 7, 5.1000000000000005, 10, 0]
  - [96, 10, 3.1348242906733237, 3.7588020314596804, 0, 9600, 6, 5.4, 10, 0]
  - [97, 10, 3.3194855725893935, 3.7062500282683266, 0, 9700, 3, 5.1000000000000005, 10, 0]
  - [98, 10, 3.383955706507915, 3.7735714852188273, 0, 9800, 2, 4.800000000000001, 10, 0]
  - [99, 10, 3.2308902366562533, 3.54784135706136, 0, 9900, 2, 4.500000000000001, 10, 0]
# checksum d11ad06f5a029013
