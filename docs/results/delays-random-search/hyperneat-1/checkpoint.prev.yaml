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
  selection: random_search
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

rng: 6722771573169266184 9076451106305242596 14510145435040464336 446111981901365101 6989850441144834674 9271249404748976184 3363847428851065072 13744679294465491015 13751232712773914639 5921136825876289980 3654425215825755087 16449118715167689496 17028775662473786983 14877631776623771360 15541289676313524036 17783631134612337652 9544628114954319963 4313189334201118630 13291946176854698962 4240037194731633668 7436983020062614959 18053090385910102386 12661791893246981707 2838769792123958778 3216074503794259879 4487770613168901405 16251795892737976210 15103337432203990814 4467129755556297340 15924768564898446714 8929899800784948823 2244753879959190552 15672076225547601615 10191434262536913209 12034390857167195991 12181804543996250852 16985597551503116007 13935472903815823193 8153032034674212653 18387448587129194405 15326507644617658593 15808211755518595593 3272376221068034790 16958066494316186037 10649077840062910055 17103417428918512333 15463103950296831201 5533242720307206697 13584350829990669110 14607960026191582459 6966017521309795028 16009328707116329520 9953405593737310937 11564336507947911673 15903082487532567803 11490534383677480284 6795303480994439088 2175777603112439731 9781141378798975321 12450080746471964972 17439622364989348277 7408463541518655962 12226131135559456057 3183324108220935504 13918294220853526599 1772137272989140926 2874912261354295890 5392433964886239620 10132403076080039429 9415739166083338571 15032120955819743473 17385707235842359790 14732252843207929498 15839883858895471812 13342819097051818869 9774370349132761256 4191440748231270622 18251537006608002217 3542026260053394022 8948315003153306495 9768699680577457396 11524066101000474432 12956799979995036088 2929483951791575839 4068012616964658786 6298716495338216322 16020596550510973771 7775032111417885809 13366319982498770463 5885852432512797418 13708607594318124655 15165496799263800930 13600971949099728648 9110395439498777882 9954052003867593539 7153732297927246014 9149230345110789659 1440862360952596478 2368479363864899040 7438377928107567702 3121492758293409183 18042879634717358851 17444667804785829197 4392923427450852247 15022205754811447952 18008320059460962683 15108593207598591089 15254386641429573573 8776465039775532809 16300979693623477191 15861138746765638101 8590906815025837501 9483190836747454213 10049540656018880509 17169452771672764022 15215904595459996007 11904435855327878738 12418112459836279712 10869328290315848046 5435039555983356454 15684218304555537717 891246164721845851 16824064997157862587 11770767595857447935 1777890802906096173 10202519902363991815 7434462725079208431 16607048392138250306 6009994743100726184 443027037451281507 6442864619366941843 12343053680976301519 12236151409392302305 14965283510971162802 7692204370367496390 14428040365102188988 3815138625950216588 17362837601757201926 1851024413672639503 12948839073999348029 7039565351926381019 12075762866463671009 992768748059910996 4851203046962042228 7758422000415695818 11128239503849917972 11336411241471611121 16573697326529553074 8194826035470438799 16984740200422228099 13764264151407280506 5239125986079911115 18330511506732285625 10236429130147252583 2567198551562842643 9047735832250802979 8673753239943445767 14178488169123314283 12240964733130328994 6073295039214656718 7259166197377526577 16097527462568408770 2269333148047134640 16736205621868635418 11369693557418371766 11000174440865028483 3092998357863009724 1829611738277875566 11727220626208316687 14022848168064064747 10696216445723404504 7929145262560939707 15086746230872359001 11542080707527561973 6951502188776049766 15968886374096491460 18004538738164995262 12319121377432944307 4924407091691274500 16888972743933268030 4167845512685077787 6184689426927697712 14870065541467236191 12232121631505798825 17208175361446359405 14843745149806240245 12159858185680765794 8775437282515194336 11033933605683315406 14306437855652656009 1892137280332029430 11912651531221859326 17840210917636167904 1621500690653296233 9053336569310246534 17966494587125586837 5466494484517213028 5787730277213041372 1365772476176262833 5987741614605973991 8207504062842965396 13784107270105159066 14497991756876541783 2925261021487751843 15569158442968084577 2822588282720869866 9169308207441204441 7352351633886422295 12112488246433533977 7795413960146281651 18053176413919071107 381920525795323912 2461685018878454131 14749194317255649421 12263485651707472928 8311928191721929605 16324526556910547840 9624951209324583447 3553364024104560597 2707093266581877604 2236500829595636105 10662190935692273314 16891902291230692146 9078933819079795182 963063922807904684 6332376546642688126 414091231493610726 13180377466780547658 2142745568588946487 11902835662842897384 10169804659523410890 2996880056183285327 224212956164431322 4783085286343031958 16906323935081699666 1575373380866661882 266155654161454517 1113396485133650858 4523052838584733443 2463859668510929512 11710001829113183484 8510285465487346434 11120538227806222153 4380088569846761519 14716930644470602377 7720318452013227117 14986738457786608243 11443534353269716703 16050574462452427095 1442375719193532479 8724491721283374127 5363452459544230435 5163909283150942409 803478887478296674 12808118023503880295 122579856871996081 2416121779658525802 2341766950660014722 16735826417076021567 17055519609905057618 2832451007682974192 851327881299486081 15566657809061638556 12584753139533836508 7148392976212969391 2462914313305762918 12973416183101960131 13363556880198435910 8987115758646467602 7831431209256413827 8016350336751603790 13875420549888801949 3608623514920318179 5998080774084316403 12220193063091584634 12811925201000713320 12661897352772206592 16672316726432398429 17827459620727528860 13256057128423616243 6238823105892114714 13677331624848883387 16623012348551204429 16977655861350350955 14560302056558894837 15255351021638872705 9546145227583390505 16197627338566631119 10496067122238159791 11005070553010055228 12355469520440363895 15827935909603385627 14365172086026808863 801185171485412513 7728792610177777474 7047311091358872799 17070535571421606751 8391840007222038518 6513753693138913416 211710528884738383 6762899663333294454 5594765590462726158 15876689490420950526 2538341042742029852 6617693467661330960 6913084714530337355 6636421368241503941 3038681770201654971 11804122951819848982 9317729722348366962 9824773200924274942 7184523045045627943 259
next_genome_id: 10000
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4010419266793146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37125220681113524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.880502882908512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.492744691117011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33954067031343516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46921676945921886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5924568612604393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03447541413321287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7273608496119996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7268032336083008, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26267617994839143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8393518068669101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.519169082687724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3580909699984769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5481569872336487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9453332244976531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4794782448239492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9190391362870014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15113099053587575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16548938873247132, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6640783313196226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05537726592067038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16937297029773335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9983762391337621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7047701231940946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02800610314160834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28717219035984165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.771726303229197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8423074988311743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8021288218209017, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06970366636847158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6839462474104521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2649367638704665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48340592746361954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07604437337642156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7771170744470821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8584381476657448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9386650804456935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5234962264982732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5233678232230152, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06931379403255322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8951347092259165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5331536276425082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07547993494207628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.00469168305185419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9909905924763303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7905970339190929, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8357988763660305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8013470576860127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8705344753842763, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6012602241857674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6868760985599505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22147363489405758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3440039489263411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8391783078065338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10572481734580474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872535996038176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.879299534385227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7364872808467939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3327000373453757, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.832800995961694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116081136592803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7762211034755726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13186198597315135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9962648670573959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4643353699335191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5775529907581374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3281354157617875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5864269338215713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.998236982243391, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009506266796243334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6161717769767991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12546416551564588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21688162056145255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12137148226776229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13834158043285383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9495283597705888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27318037558379427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5753948357274337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13016152510356305, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13486112770831515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.814611842585568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14531475142701344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8074492119857692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14897742397416347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.355724973402463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38867097763818625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22173994284213538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5358546340793606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8378441632878231, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2066528547735278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39684065475694363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2195310359474616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.547068348010515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06844791571888309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39851182705710886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.323997398989436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41211844662123176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5751163616693173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6100352016322506, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011171046841670806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5204011489785305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.597159432702284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7020069487849785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3086054937656382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463905227123373, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6753548649376384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7187333273914029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6461883915181399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12596059865183973, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9462174103010108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5363629100103133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29375965938398796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3279398449155364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04485109341014604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0718116173945722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6573461864097128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45399390117653704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9966634687904019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9101752349211498, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3938416154757405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3690488979924125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42381906767827915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.516854357875995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05291890930315657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2948714464501907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19120934386316768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8955850637878078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5182693927368662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041716236183188204, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5025263589020961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5464663388407416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04031328683887603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6936642455302144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.572895559967395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34401154459640226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7572025594314435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23195659011367908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03061881828362889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48604425854486144, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7408618622597318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4594947215179197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0665324009320385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4909114411914137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8790774470781748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5878086953054631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9443056112047719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28226196547195626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9111252687002145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03237392296863861, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9898987611395198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02389286034346516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.87050968841511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8216009840778873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8418455962984779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32837144624633297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7705968859620376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7057244930388393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7332542593186142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19888865397618183, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9277045352968891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8809265570508629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5513757834803117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4069808431387494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9035754759565047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1121793689002355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3313075571594819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21183735793233138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.354541873070926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31727464252860194, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6637842769286357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5006855625509048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13693255728024134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6385829480053244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9502414026996726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7714172114377249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7496983379318884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08505610903282723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7450312354079764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2976121226549644, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41968536365643305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25021638997545503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7161651949250909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9094047013674786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6324919136803884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15557394938961622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33510208252459806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8634402029851502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9301935551911169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9449604580402624, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3619868876155965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48697196081072325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6837165093381541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8821150321181825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5963292368224677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33020852050002714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.026346595934764405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6147739903955627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4351916662588078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9750283413971186, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4932583950383642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32893038243562267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7153059034404954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8830578681423502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2966973368942585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31218544594930364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9999963533422127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49731332725419763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5497092116356928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7403220280323757, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8604030497166351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7548446437276228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26045861900545364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2949186161669868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29393781736452906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37043613171465495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13386572550456677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4554632104968215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1549975255903755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.653043967739769, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13317957041389672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906538091178855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7653421266883633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8009557047434546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8935653862623409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1737498059556828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8528242295691664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3514016867054073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12083957597499118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49733859417887927, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544434737741708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6411809510230626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23529559724720062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8295877154554676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7859008354663126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33835266132440167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5663114268568434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7079065072372486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7265745853484709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.840968171987853, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15152129539671377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9397324751490488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26746690330626577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20186424415713122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4087944346421146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8614873451311782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6284271208274685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.546439930080932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6597983934836105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10017274901473971, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7246688215556432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9198820101549237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5366735167887076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7610014706184567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32994468337340743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7200565682608722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7935859489260138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.625022580013989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.808252696377358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.014519691584013561, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2003767858279386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07983633323839756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1442214792212575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6219249440533987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5340734074669189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.995278481129868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9114367811923059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43456121838984285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30451364908856227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4444177939757208, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026031592584844443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5654105601325017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9283849993349202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5436986111399209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38405275937162187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6881202522092766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.866525723019911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5667104805583341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9645555787191535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6407396878100722, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9462737280438271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4866749435132698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6386760393826751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0031340396866550435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4471372509944138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41837594843252135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2824878975148586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26972338740892154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43963702416966766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12731381766504102, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1287071223673446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47361148975090384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43793231526195564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1534700173286696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5760112354167608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.696534006617203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7882639871931267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3475975078883973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5568744810440827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4868578408087647, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26246796293808083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5102505082031386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7982569548656486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04099614885724612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21915414004202316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6679145572108187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43372746683524377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06221674017225465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13342898883151944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8056677616390437, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2655331646720467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6006190625211936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8245361611809361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.905823544245026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8645064195708851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052304833026430186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5028114181932155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.885577214327784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02473572387411771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5885281636977366, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3123148160067182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3637007656436153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9007981969319248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7243318538004782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2780241164515571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9925727328294185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48199554903477093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0006469994594553441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04713353083273342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8170334405966644, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16212460312915078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46592864723911864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5958336711730745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35257673459366745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04160793748674352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10175848324486991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5120872583231102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9333113687389321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.052056483724252756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9159881622440078, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8916409963421168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5971489504819976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22598383911034392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3124814294349234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14559108493787254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4650500515307272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2982935358946601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.949673744687104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4485409939789129, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33279672954212236, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4971691957245863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6978059427925225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15286014136274328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9353500911976405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.073509916041411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15229064259044445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9112456068910397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5992917472950949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597236658809144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49796947871969777, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03553786285815708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6137292002295867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5857021065959818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0804638961982711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37223713062559693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8654011461405442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3274806531508674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2862891725822361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9041176812302532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.227889812535796, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42305215675165186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5378395617798584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15662847113964817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.774934722668094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9475797188958293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9028892657801559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7570858713915298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9190213864256951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.286949190600291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4351510658355604, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8944384884554424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9819280934293011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10238755793927057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23918402247465043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5514051132366353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9103650440593929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6991531022188602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6897685691829081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8789997232505242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7770678528314643, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33530944106009275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3756490153319225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5745672091494496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26650180046509986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04262366484182567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5744089542530364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445238233993454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7852713742509676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3105405108227466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4083537635205392, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8500470835345211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12565314417313966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10407729910004515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10706212471928245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.009787910542013556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6889242033255445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48339540705755213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47132444264144535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6171170553996519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009294975500578229, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.760071991690171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6471584024737376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.974120970908368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7129363772630493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3330228902949719, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35400501628000414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.506130778837818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4258057956625223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09393878537288769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5200466044955199, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004706110580762646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6183174373197791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5990353605284815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7994632001496793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03513512803394958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.759160289452881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44090323055258307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27913871825196956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18586353247010368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.619312778288609, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08397618092868475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4113832980253911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9351568406703006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8051626130032299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4585171295956041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3624046413279711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9525642026902121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34059231309215554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20402041529178128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28855707960089827, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2363700877736732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6226830849404454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19418145082154603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7443419214847677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7253347646218162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5903074583591088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5672658331889853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6889912226673913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33321773793785603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.797658402209168, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9281151500840052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4622255635493788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5714812435425598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7891251394241188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9255438585647366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9875042769429321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9234183720074833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40332217546177773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6063534817952219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7213087721811151, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8909528540647365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33208138226962647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.623158323740383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8567373721122216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3670732888955033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9521757404109517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6871265657105368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09287808845153167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6179606167906269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6601535001024113, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7439409089077436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2647232430265829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5725982973561023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7981391485861979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9951235896837367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45287294571208614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.364817623589607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8541176695143702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41154658290983304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6831327986466433, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6032201848739058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4539235310253995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1505738810577939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8022502989681177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13547738328517744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9187775615500737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4030816086137081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6724274231453935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2845864103048925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8566632941519776, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9673536013491741, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30114385097340746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9700053838652765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4744852343384296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10857596317615092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6212327315073363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706960150481963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.795292786233269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31038240334646505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49279455020453855, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17213025113896419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.033079246821860586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1691496352831181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5766873726492594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13098000540385413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0033466226274430078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17651465608037764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5168042307682359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04399384462273459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9417974058149674, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17077454067966702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14138683527219387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.033361167430136396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11288171259947588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7764693530214679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7447219391582147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12327382599253656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11318005284097898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6404224453193843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09084376945802952, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4333192769152556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23569708770415643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3375660758199266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7269474897268373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.541912580388926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08526191482057155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6577495994542233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9033735311190079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6960834930692086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04814355729790587, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7744432056487447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07830116998152636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.685396466798972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12394034175824808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20155644910764936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9728643564804318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8502772081729728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5013305598660338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3405039821956639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5597148837399324, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.015972691075695877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6051256572194006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16255311578757503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6462569622789722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803939716829694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1638866058786137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26446541612913044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2637868998510742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14846486912992596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4822218653206498, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1681569909249434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09189428557253643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8323896048684438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7272822538453734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06763731722783417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9130013319130705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7626571295529658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7736183451216263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6228025592422846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34878016758715136, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47172248150892004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9044254688593818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4282797646890566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12435449385050013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02774022961868461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8742347456615689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9186483418123936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3959652229147492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575959309032733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37030925241146373, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697918152313437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44917172570953445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5081896381442839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4665501929994955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8353442495365591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.868107886958756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5912286027873797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8197640221300406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4450110746376881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39105865221214064, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18582806310778444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15613753340960757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5067902638743982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1663294585685866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7949958943177367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014839120593933997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5802594952494711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7570191206257177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2122466962952052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9646072743097907, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9394928858483902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21274102967207975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.156531212952717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.055661403054299674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5263446450094018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2642528632486547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4874788646364536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7935527820385941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2905101172379225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5120222446663596, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37798939621041905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8678899079962354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2779772583068365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7427299893890609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27648702351738286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03218040759483065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16121987563296014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20392335027786146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7745561890776693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2923086759841538, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4481229510647662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7094419687962374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06967642823139752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8117733185085374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14116758006625085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108690880252125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01485937605396681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4479671089695929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080938654847732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9854092767660441, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9723960072706104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7559643468535464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9868244978965137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3239281897011035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49769407300521595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19558517329213898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9799055345190357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7854567436229762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.331414799218235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09689585250225252, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18931979971726953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13819758932230508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3249364152529255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29438160071801067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0576939628153772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.592758117465332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24752411124801754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5894914204819417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4485435524528081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12854188851179438, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.019867417136942844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7398516720206001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38468782335229146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4820732211266159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2306081872479142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8894364446645788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7375291271308166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9680351804595322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026637403075765675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5280396061935086, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.161275526628049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.023424419146057307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4196743689875828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06109856529809954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7693725259866406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45497254871651194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.007630273003105259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5319404488460697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2973008141132718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45474087277346187, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22798448540132155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7216423046309046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3168883363819657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28718433878039695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9714520715852033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3848529131528793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1954965834388902, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.695680602259066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8312444717290264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7992206582058099, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5676546588350075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.015436374866339087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7533777972917495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1620838099212245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7161703028432758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05076789814950344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22509951016672125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2561234939562558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.010219152773499163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44119703436515834, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8963236790322289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28809848832157936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10371002097311144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.368539704852894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2676271384776254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35423978069067275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08973739797770741, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5932157899818176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10237295219824416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46928852542568267, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10155925636874352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1526113058087819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4580588446212783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7185524588332428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21050470866593463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8353037223197759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275198777780156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2693613050846291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7123485498504747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6053007580490135, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39336337436969937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49731331355772523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23546800664609147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3870468622365244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41555981185012913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.058157682263052735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3240863205868363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6405503853509507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4953127448336456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405162438911435, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.563876931526782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4287789823104655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6638216765667575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25141732471692024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4831527346635025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5647710860272188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.794356275312819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6330162263941495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9009236408121373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.066984774416053, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1323587461707505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4724881703392647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5284040704180173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9905504322534717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27315162290083106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44989265184309724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49315377411659544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.135175443199679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250138959611211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19129013480023982, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7914892255480825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21607687529917974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8486171208522368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7734692760441788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6137733940701824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48743848060245787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6774915542924642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9411334765035135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25758445650056183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1225498117210988, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20519772755356813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27407604432208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13916056467754712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13132193870824116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14808234010859356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2075589877175663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16848786817940087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3043076357439234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7196275354782005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9353021971488145, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7143566838789377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8889681383962613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03333183395377892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7115511062327593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18252647223260698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6292063470390747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04932973743876978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9598479898458796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4093204637040091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844200542068684, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8351309794979977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29011047548362634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.975740734355522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.659485642293343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8873247187027946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4481926391708364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8230114724695423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5158261713221666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7423883430500673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5424012474281577, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8914082044737885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36234030738982126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7374789781445126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4450601356332249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.037380168478147846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24643104801909477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20990381787561874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07618208871647103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.787986304937313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7132582214750995, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5795097842053045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21728674843719942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29170662768704303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6739796981873922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8542110358376909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1775207740609539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7772319192919581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34368955625297204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43685681338049065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46032591666090683, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9993266917346928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.583475628638745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22825914403052328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.219803640434451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6815429812766609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5550923681497577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22713680427769734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7008449640182957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4762998487696388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5740962846980364, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33053017480596436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6432469768240601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7662657203093122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7666036897248865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.027554761448017162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8859608107703496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35745866860178244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4231729204174892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5227678027234295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9416947803357707, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3775773330305685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8256155134764294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32471883336761564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2236600946934293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34278707692402266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6290313076338414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2620341652724767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20261276442123344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4807903415924728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7474841603008044, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11212450576832911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043556766277579984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6253551797139036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7853277308910878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5928808998056161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8949594987485809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8535040688096178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03867125442428532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7929588114799393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10198825476289541, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17362355313237754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6877036213550207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9678776044204418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12787336771829705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7018260363160871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5134963816524367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2828418423222028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.051389365656567154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07575758325081194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6157603288400395, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6338191914102014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5625764758296685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13799263837762776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8694392129876685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3692590710715058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.018909322660783268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39093567271366303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7138735626414972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7140092386549972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.534019836595151, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2470362319129964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7022604548889197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9716832862032587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029433468748115477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36221585532251654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.905929423304461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.338262737612516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13872539239322834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9804430116678746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5074702625151666, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43442071043050134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7826493713208444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43301703938760006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3586301711403439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8089113559279151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6259059468739874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00770229770176134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14183890907386476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.054728160756045474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31153625352282943, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3899263593186484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19751303702649192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3499476086103217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7922994938624237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6691993772755598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.504597894661843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5074557742887669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03779086785184149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01868952463724205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16073646790798835, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7987273082206987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17513001013352314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5746821341267703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7923040238703187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07104369722260095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12829332637933755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7885854376353616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8776764594374284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7184313090876941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661827471940053, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6482863691427141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7102134696379836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4054075603416256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3357364926316444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5597181788204348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15056782336869978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33503874197113004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3805764092948314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3390974784835794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.216133504064568, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27250087076802787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4705091657631246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5395903799772559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9921382338270845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2934671761565446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8037210667597343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.012748751267140257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17374880203694576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5814200801243423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.030868969286120596, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8365885698755147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3606776289124165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29650242019870676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5795480785576543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9509979436321911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9862522392539508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.969928002770561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8085436909527972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9820929821647397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11843243002960024, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7774964945367637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19800952155691176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5744753242124909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46088743123611464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41701527887719303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8700833489014812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11835532206263433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30015122743907496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39548735392477696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3341005238600627, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23076209509357581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5364047445519828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6538408229495893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9316034541572291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9126044171471221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5675712389155261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18578439742449704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7163799543077862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2035559716251889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9378635755406493, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44440301380799885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6051664501563983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14577891342481752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15781543097340456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5350308400436992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17219657194141558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46220030406233215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3643168375815997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42899966552223234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2668200048622549, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19966964534718512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.694557592382187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2615626713428538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6075961205347662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5153548728078465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08408684287995283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19895525719684004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7092972296511397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9299297003184093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15863987281683145, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18437919830506178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6381482782447481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12247758816851384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6246739493980942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3859572758153411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8025760415135084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20986513836970389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8583072096014142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2330843758222969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09763189608977729, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5766597872974457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8591848357533951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24326344600289684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6421843666163336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5984950549307302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7258257027977311, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.444576712404537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8260444576853037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7577747093275446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02481087922466818, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8906185613594759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8518236346217221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9956506290372471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.315899724678149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4193609169169441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07886546366833147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31129325940092434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5854905189846491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.996624971813628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.605111056900733, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6759027288967623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5112747737279313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.526023140126687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03335273603254696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5859281661077029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5488221096136623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5610981723051709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39157367773826657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9255019275554943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.919710371360869, enabled: true}
species:
  - id: 0
    best_fitness: 5.699411074797313e-07
    last_improved: 31
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9801
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9084031691804644, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5026558517824904, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8144268318399892, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.874193555457552, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5581003870617389, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3386363314006504, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6527398889627769, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5072737620864072, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6200770018950317, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2570583227827774, enabled: true}
champion:
  fitness: 5.699411074797313e-07
  generation: 31
  genome:
    id: 3153
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1814642291439943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5303993543484713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44690822314482515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6763907565656835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05438480298849524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9405155613643195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0037588659338800845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6793114218008067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.059806264478007964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47173068532485884, enabled: true}
history:
  - [0, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357826e-119, 0, 2, 1, 6, 10, 0]
  - [1, 4.192929100876594e-201, 4.1929291008765944e-203, 0, 0, 123, 1, 6, 10, 0]
  - [2, 1.6107987728086738e-135, 1.6107987728086737e-137, 1.6027245426513877e-136, 0, 202, 1, 6, 10, 0]
  - [3, 6.189846782574579e-163, 6.1898467825745785e-165, 0, 0, 340, 1, 6, 10, 0]
  - [4, 0, 0, 0, 0, 400, 1, 6, 10, 0]
  - [5, 3.284139628579496e-56, 3.284139628579496e-58, 3.267677672140601e-57, 0, 557, 1, 6, 10, 0]
  - [6, 9.060665521913764e-40, 9.060665521913764e-42, 9.015248366129291e-41, 0, 683, 1, 6, 10, 0]
  - [7, 0, 0, 0, 0, 700, 1, 6, 10, 0]
  - [8, 2.685988270524191e-240, 2.685988270524191e-242, 0, 0, 819, 1, 6, 10, 0]
  - [9, 1.2332816988671828e-283, 1.2332816988671828e-285, 0, 0, 994, 1, 6, 10, 0]
  - [10, 1.1364932831575426e-18, 1.1364932831575426e-20, 1.1307965390978133e-19, 0, 1007, 1, 6, 10, 0]
  - [11, 9.242236753330677e-155, 9.242236753330678e-157, 9.195909460328987e-156, 0, 1173, 1, 6, 10, 0]
  - [12, 4.748955759348146e-114, 4.748955759348146e-116, 4.72515131992653e-115, 0, 1284, 1, 6, 10, 0]
  - [13, 2.1857482750414575e-233, 2.1857482750414573e-235, 0, 0, 1302, 1, 6, 10, 0]
  - [14, 4.2081575154984634e-113, 4.208157515498463e-115, 4.187063861286772e-114, 0, 1460, 1, 6, 10, 0]
  - [15, 4.166511585621605e-72, 4.166511585621605e-74, 4.1456266842526765e-73, 0, 1547, 1, 6, 10, 0]
  - [16, 2.458411639048388e-47, 2.458411639048388e-49, 2.4460886960898447e-48, 0, 1659, 1, 6, 10, 0]
  - [17, 1.5922369686427453e-91, 1.5922369686427453e-93, 1.58425578069626e-92, 0, 1758, 1, 6, 10, 0]
  - [18, 0, 0, 0, 0, 1800, 1, 6, 10, 0]
  - [19, 3.591282206772639e-99, 3.5912822067726393e-101, 3.573280678843316e-100, 0, 1979, 1, 6, 10, 0]
  - [20, 2.4994187291760446e-63, 2.499418729176045e-65, 2.486890235599162e-64, 0, 2032, 1, 6, 10, 0]
  - [21, 1.81692030518953e-09, 1.81692030518953e-11, 1.8078128778875078e-10, 0, 2174, 1, 6, 10, 0]
  - [22, 5.789838327823308e-175, 5.789838327823308e-177, 0, 0, 2257, 1, 6, 10, 0]
  - [23, 7.709365596537097e-119, 7.709365596537097e-121, 7.670721916616386e-120, 0, 2344, 1, 6, 10, 0]
  - [24, 1.5815055160476693e-58, 1.5815055160476693e-60, 1.5735781201822513e-59, 0, 2439, 1, 6, 10, 0]
  - [25, 2.7190167975201983e-204, 2.719016797520198e-206, 0, 0, 2557, 1, 6, 10, 0]
  - [26, 1.088302026407983e-309, 1.088302026408e-311, 0, 0, 2692, 1, 6, 10, 0]
  - [27, 5.115113405967873e-185, 5.115113405967873e-187, 0, 0, 2762, 1, 6, 10, 0]
  - [28, 8.175728169016603e-45, 8.175728169016604e-47, 8.134746817370234e-46, 0, 2874, 1, 6, 10, 0]
  - [29, 2.1612297043495524e-281, 2.161229704360969e-283, 0, 0, 2978, 1, 6, 10, 0]
  - [30, 8.382459432262829e-201, 8.38245943226283e-203, 0, 0, 3069, 1, 6, 10, 0]
  - [31, 5.699411074797313e-07, 5.699411074797313e-09, 5.670842418329662e-08, 0, 3153, 1, 6, 10, 0]
  - [32, 1.6396872357083294e-30, 1.6396872357083294e-32, 1.631468200313861e-31, 0, 3204, 1, 6, 10, 0]
  - [33, 2.2506492527750977e-59, 2.2506492527750976e-61, 2.239367731844619e-60, 0, 3345, 1, 6, 10, 0]
  - [34, 2.8347549751606555e-40, 2.8347549751606555e-42, 2.8205455875603396e-41, 0, 3474, 1, 6, 10, 0]
  - [35, 8.890210081046025e-257, 8.890210081046025e-259, 0, 0, 3544, 1, 6, 10, 0]
  - [36, 4.964839476490023e-159, 4.964839476490023e-161, 4.9399781826478434e-160, 0, 3625, 1, 6, 10, 0]
  - [37, 6.130952270167801e-283, 6.130952270168351e-285, 0, 0, 3710, 1, 6, 10, 0]
  - [38, 1.5211945772821115e-301, 1.5211945772821114e-303, 0, 0, 3819, 1, 6, 10, 0]
  - [39, 7.693884998933708e-299, 7.693884998933709e-301, 0, 0, 3900, 1, 6, 10, 0]
  - [40, 2.3265394054131086e-242, 2.3265394054131086e-244, 0, 0, 4080, 1, 6, 10, 0]
  - [41, 0, 0, 0, 0, 4100, 1, 6, 10, 0]
  - [42, 2.426410646970256e-263, 4.072871399040669e-265, 0, 0, 4285, 1, 6, 10, 0]
  - [43, 7.206449341319508e-175, 7.206449341319508e-177, 0, 0, 4331, 1, 6, 10, 0]
  - [44, 4.170491944833093e-26, 4.170491944833093e-28, 4.1495870916632864e-27, 0, 4467, 1, 6, 10, 0]
  - [45, 2.890771437110306e-100, 2.890771437110306e-102, 2.876281263471413e-101, 0, 4514, 1, 6, 10, 0]
  - [46, 2.905684087869244e-36, 2.905684087869244e-38, 2.8911191636305005e-37, 0, 4601, 1, 6, 10, 0]
  - [47, 2.5855216289492494e-09, 2.5855216289492496e-11, 2.572561539171946e-10, 0, 4706, 1, 6, 10, 0]
  - [48, 2.970866442489172e-66, 2.970866442489172e-68, 2.955974787598364e-67, 0, 4822, 1, 6, 10, 0]
  - [49, 5.422716715488655e-25, 5.422716715488655e-27, 5.395535006899275e-26, 0, 4938, 1, 6, 10, 0]
  - [50, 0, 0, 0, 0, 5000, 1, 6, 10, 0]
  - [51, 0, 0, 0, 0, 5100, 1, 6, 10, 0]
  - [52, 0, 0, 0, 0, 5200, 1, 6, 10, 0]
  - [53, 3.565343479681261e-279, 3.565343479681261e-281, 0, 0, 5304, 1, 6, 10, 0]
  - [54, 5.5135763584895285e-43, 5.513576358489528e-45, 5.485939210225149e-44, 0, 5485, 1, 6, 10, 0]
  - [55, 0, 0, 0, 0, 5500, 1, 6, 10, 0]
  - [56, 1.0899007399680497e-135, 1.0899007399680496e-137, 1.0844375439614159e-136, 0, 5636, 1, 6, 10, 0]
  - [57, 1.0987316461900133e-202, 1.0987316461900133e-204, 0, 0, 5712, 1, 6, 10, 0]
  - [58, 9.774668359948275e-133, 9.774668359948275e-135, 9.7256722200321e-134, 0, 5896, 1, 6, 10, 0]
  - [59, 0, 0, 0, 0, 5900, 1, 6, 10, 0]
  - [60, 0, 0, 0, 0, 6000, 1, 6, 10, 0]
  - [61, 8.880826059880327e-77, 8.880826059880327e-79, 8.836310360710006e-78, 0, 6148, 1, 6, 10, 0]
  - [62, 4.102687241368175e-149, 4.102687241368175e-151, 4.082122263538949e-150, 0, 6295, 1, 6, 10, 0]
  - [63, 2.5174241262036635e-153, 2.5174241262036636e-155, 2.5048053794417582e-154, 0, 6335, 1, 6, 10, 0]
  - [64, 9.375128929561971e-160, 9.375128929561972e-162, 9.327644945678599e-161, 0, 6470, 1, 6, 10, 0]
  - [65, 5.733409349568133e-132, 5.733409349568134e-134, 5.7046702746099566e-133, 0, 6509, 1, 6, 10, 0]
  - [66, 0, 0, 0, 0, 6600, 1, 6, 10, 0]
  - [67, 1.233942738385096e-176, 1.233942738385096e-178, 0, 0, 6732, 1, 6, 10, 0]
  - [68, 0, 0, 0, 0, 6800, 1, 6, 10, 0]
  - [69, 0, 0, 0, 0, 6900, 1, 6, 10, 0]
  - [70, 5.4623644028842065e-39, 5.462364402884206e-41, 5.434983957768195e-40, 0, 7008, 1, 6, 10, 0]
  - [71, 1.4448785662453775e-123, 1.4448785662453774e-125, 1.4376360215587766e-124, 0, 7154, 1, 6, 10, 0]
  - [72, 0, 0, 0, 0, 7200, 1, 6, 10, 0]
  - [73, 9.826591108445612e-44, 9.826591108445612e-46, 9.777334702486976e-45, 0, 7311, 1, 6, 10, 0]
  - [74, 5.635442209176861e-17, 5.635442209176861e-19, 5.6071942006713634e-18, 0, 7432, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 0, 0, 0, 0, 7600, 1, 6, 10, 0]
  - [77, 0, 0, 0, 0, 7700, 1, 6, 10, 0]
  - [78, 3.100316412405899e-299, 3.100316412405899e-301, 0, 0, 7877, 1, 6, 10, 0]
  - [79, 0, 0, 0, 0, 7900, 1, 6, 10, 0]
  - [80, 3.5256076999282536e-71, 3.525607699928254e-73, 3.507935369594979e-72, 0, 8007, 1, 6, 10, 0]
  - [81, 4.204668890625806e-85, 4.204668890625806e-87, 4.1835927233657124e-86, 0, 8130, 1, 6, 10, 0]
  - [82, 0, 0, 0, 0, 8200, 1, 6, 10, 0]
  - [83, 2.2484861687122606e-237, 2.2484861687122606e-239, 0, 0, 8312, 1, 6, 10, 0]
  - [84, 8.710736031585002e-136, 8.710736031585002e-138, 8.66707291937907e-137, 0, 8423, 1, 6, 10, 0]
  - [85, 3.5085194396732288e-102, 3.508519439673229e-104, 3.490932765319217e-103, 0, 8565, 1, 6, 10, 0]
  - [86, 2.341898255122703e-129, 2.341898255122703e-131, 2.3301593428290065e-130, 0, 8616, 1, 6, 10, 0]
  - [87, 4.61286092598813e-79, 4.61286092598813e-81, 4.5897386704781954e-80, 0, 8749, 1, 6, 10, 0]
  - [88, 1.1258797035592989e-261, 1.1258797035592989e-263, 0, 0, 8882, 1, 6, 10, 0]
  - [89, 0, 0, 0, 0, 8900, 1, 6, 10, 0]
  - [90, 4.251006774036804e-25, 4.2510067740368035e-27, 4.22969833522176e-26, 0, 9078, 1, 6, 10, 0]
  - [91, 4.31049494589585e-217, 4.31049494589585e-219, 0, 0, 9117, 1, 6, 10, 0]
  - [92, 0, 0, 0, 0, 9200, 1, 6, 10, 0]
  - [93, 2.0355756012647547e-110, 2.0355756012647548e-112, 2.025372150539188e-111, 0, 9314, 1, 6, 10, 0]
  - [94, 1.4902053419320645e-39, 1.4902053419320645e-41, 1.4827355939315755e-40, 0, 9415, 1, 6, 10, 0]
  - [95, 0, 0, 0, 0, 9500, 1, 6, 10, 0]
  - [96, 1.8336705334655174e-13, 1.8336705334655176e-15, 1.8244791445907828e-14, 0, 9659, 1, 6, 10, 0]
  - [97, 2.862573987281721e-119, 2.8625739872817207e-121, 2.8482251551335176e-120, 0, 9752, 1, 6, 10, 0]
  - [98, 8.435696629827153e-201, 8.435696629827153e-203, 0, 0, 9817, 1, 6, 10, 0]
# checksum fnv1a64 4f631b839b564bcd
