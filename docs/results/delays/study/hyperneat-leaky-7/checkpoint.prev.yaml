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

rng: 16416660673778341019 14568401184816751277 12462271667765017902 10775202564657848960 11560192612520674163 15549748621462171786 1698217425413800582 7316797496873816520 14903461236140093836 12454968059808117064 17352028805467313470 18149452431812539268 17920219464943734357 6082742368333374632 3345761438088729851 3499568733101357311 14290689701128644351 6121889323809062903 9823517005137811637 8495486552523354854 6344737464365800643 3442195342575784818 1997379868609208301 4208539003012576830 12744516549738054916 1635174222773636346 7201712279454253809 9556617725853363901 2866798025901990984 16668232234909397338 2545022679398104142 13138655617309124391 12637320109927204776 5139080321279861486 13394605562889112780 2164756889159477217 17020909041129243587 18402099983286386230 774505902972950198 7531479662460532563 4639187513724354319 6836950207288883507 4439131612437766205 9752854464510695627 494425025629371833 747297610390417194 11282342816270342372 11484642268016256855 7585393802179285641 8349348156626084010 5836308650138208351 17646858334826770361 3257137170257356386 15595419732831202293 16610247867650596726 8400437046730162361 10918094967911319962 8261687112889392475 16312955269936158162 13702246358964038467 5826500456540626168 697827685225190538 12650121045847591644 13407273122442583756 11335395257150122697 11340394516562121926 742601840395578928 6694477867763336534 11135342118182333395 6820280487393408947 4843125701159691071 604905702376701043 6150053322182769193 2613104876938788098 17464758995179402602 7695255426985691844 5905629933180131504 7600482798727896896 5188917919145751296 13894004796927299932 14701849635541352176 967110180097154587 6019556404406852613 11885827743638818504 5506006211873596047 17544787491559243574 2811821292722029705 15672659127865532662 7481461209557347812 3282744656731433651 2283040813297744282 17294820711040427501 2212298697720582740 16834620183814074807 138548541232990695 15671154301940143538 11180489456195249007 2050169476065512832 5397552505549032754 14098001826772118584 12735551191416409563 3158605219489638041 17261011543386348160 18236854322521570910 2756568418089640162 8852298819019966072 14104227314784297041 7919779136824488701 10896747578329902834 9458833101077701392 17415674629473738104 6931527460950084523 9563912633995057043 16540308233189153652 14878675079559987760 8088546160384187383 629469942768236136 9863052739988334555 13989239637025783515 13287378234353612476 11703842557367643397 13656954639043838537 3126990632620081309 6524605333019710750 6717137798301978204 12445116605484832392 16139198584401476600 11516783308828826156 14195552601934932478 1517226484088380381 6458522444096405140 14240626353507457099 10573450069548433783 15126192125658257465 8318912690532312440 6096977388643581887 13417279688399074831 4358401940194337297 1718781107377260287 52964690571901241 3087116835329363832 11701509706859783176 542743813801530965 16182588803640994641 7797382824898451192 5450450306442538786 16098616393240909253 16539894017951604283 7477691697402353233 4524022699786655015 10639834212371868752 3551430084132924259 12519994381215400172 15414464210470594217 7549252774134551786 15226465358247299555 15006577123282497930 12592701897348182690 9058381917468563124 16914749555687793747 14043706355607874895 4016360647487717706 1324180505431177875 4262076342409996845 18309852276175996465 18409318262544690083 7579876470677985118 8499161788051772511 18332989842502538019 5855024850409151978 14910389028277646974 4405858220121498002 14692369971417442708 15198532715009466274 766759494627169795 10032929430520880901 14663809112486203335 5088658972903160145 2290787285964345379 3856938088909422666 3685522615208073235 10586774472756252237 9521096616398210165 9261900187624893257 3276281941852021402 15035054337269283475 1221119835006279725 14413206785842700867 11931112787582216486 13105203473168394365 2127657610006843563 2702343932422719583 15126880614788601801 5343290267822948484 6493562756855678530 7921070595226973586 2990417196559082715 3706624659566784236 10009898234762029994 8088136364143486077 4472767325144853705 3724518458465382806 2496538078695167764 16512762063833318138 17099566292486867503 10407247709808627767 2339202874364182711 7129214135864640741 13490002357057516191 6187993276740529189 8784105321464009738 16657480442434055674 15894604669430321809 3281819524361010380 452422054595365430 17970341562229703869 17542890514356299464 3852271623446837337 4005627835479343088 15948307228065457968 14924457975732125986 4997838817706752684 16285092075318946668 17535690915628141301 17311024352566993858 12456608819155921340 4096217887604127643 8266885568017725112 2877242119549393117 915606922949768037 8630225446159682878 17494041229511474702 2082441407042082611 15919110528983530294 13821707281190848550 14126911572099967195 11544935500783754067 15399428256930701573 13215969010276487280 8180967934199752003 1461525871396446744 17079009347827590791 17578715392590438400 6519691262873879986 9078974603973973959 5866330215744628177 12110108111089825677 13276365271121654179 6563456450310478245 5819004509979030871 15157699518328108643 11029277045175984043 1140486443819296164 12134302848877740498 9750916558409348296 577685672533089721 6484126856292618846 11775508832571638770 17522000148668094084 14912567237418048942 6643454378778962657 6795669562319497081 3749466961251408572 17897214913732084810 1093474356459651636 4818493336583924661 1179467627770520623 18265800523764746570 10017449836488320099 15315672402724560704 768772893458026564 8587800270985409481 14198203086827603521 15443734536282556939 5324167946537933370 4297604895807088883 12712382547345323676 11578690356096261195 15661019182264420696 9725228248327445875 3362896985672649810 17068708452931342632 9623608593352722087 3790318684227222380 4346445099467145484 3054879653680657833 4429941743187634395 8638460742217582806 9905288608393712983 16395171840663369743 17953998441230767930 8871623583637848961 6099626202278784802 589713816086585341 9515401926709570649 10824020020936422289 1437669534715417905 15544128761392551608 5678984900214624324 5897319113692180700 230011971496476500 11374411199300736971 15748274773045236127 13935811308373791552 11935430384589314045 8097369392454258479 18090199930275641666 12198619789625462765 10077812517877033879 1554386290544861145 9970981756074236827 7585678576141105735 201
next_genome_id: 10000
next_species_id: 17
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 11, 18], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 9, 14], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 13, 22], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19], [12, 6, 21], [13, 5, 23]]
  splits: [[0, 6, 11], [1, 5, 10], [1, 6, 7], [2, 6, 8], [3, 5, 9], [3, 6, 12], [4, 5, 13]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07854079502288977, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2507764957567957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3672664401792722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06070271650853959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.262146474757344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8012961576157017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11921023982638324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8272631757976701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5002606121049116, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2059225204057231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7221736246306742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1060135872482846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4596406021182875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8066222119940434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6570974978984361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7445313816092356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6745162774090088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5765274049059346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4246084648598412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1270357066912187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7637494661006118, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3230130913125397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3209262776762785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4043962209644105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7039429853826589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9788699600059046, enabled: true}
  - id: 9906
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
      - {innovation: 0, source: 0, target: 5, weight: 1.430729882984485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.706714344247501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7297288116374021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03820145198675898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4129258402678708, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5460234505169779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4202455010004147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5090792561733075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.27737729589166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34132733710448193, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5266923701798625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9672132600652437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9230833078875962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.823961315697088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6160193061235485, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5350784416125675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4629640832428248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0412608731414692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3039550511897067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.891294374976175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7333741839488187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6369026198983567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3393560433606853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5449662006963878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2691553535370588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5089598363891246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3483692688052826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6741649994838551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2860485874039564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.637010899933917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2182105776054444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570707179411799, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0058377505664777285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4353616253424397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.281090525002139, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570707179411799, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6758633763521114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9486052731731303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9285688649717083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3002765099610826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4338500790700002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0705534795732623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.216752914686928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26735205984570803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7397446976693811, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1300918136143165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.571025632263676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1420517653976772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9352158226244023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25618336504095957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03820145198675898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4930407574529814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9299848543690175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8127594618711751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47547283110872646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3002783619913976, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.267123163992087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33193185488215116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8584115972960074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4008040161312193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4043962209644105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13847896122480685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.706714344247501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44413352393136735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1300918136143165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9285688649717083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1420517653976772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03820145198675898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5006461253946695, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41878827929023205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16590632478994077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.23968224733119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22237166772134037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570707179411799, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.834062505129074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.679335444329783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570707179411799, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5177462676754123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29178338468884935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48325659008384325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5138280454471083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5090792561733075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.215640866510878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9201528791842668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.187520118411202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4596406021182875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12594607328835372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3797223859792043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3708658566878864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.253643036551345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2182562046351824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9276763063090665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911092125525714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.602001916332769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19386089004886908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.253643036551345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9230833078875962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.216752914686928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911092125525714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3547322460579728, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.619674596237688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.913331960835584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.823961315697088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7136445297216821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05066040889155293, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4713867173154025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7994194206716241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1738899253629413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6462032686113072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11738735764312658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.215640866510878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.823961315697088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8523160850035352, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0684758116097957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2190375542423437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0568433381471434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.958737997846052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570707179411799, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.661644406453611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.253643036551345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5585931982598041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47089408006374756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19407750785476474, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8055596428256555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30154323398679805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3754164521904695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6211250736933276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3107848322895933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.864753921378166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04764142371625235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2853387183894558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5895057983743563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7761377636419174, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.353893969958055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4930407574529814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0744590811948469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1019509109904866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5753603565171175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8508323453351324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9791216829647673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32936338075828364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3002783619913976, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6776555516435084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07902198010155012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7782189951131749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0857561665781723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4043962209644105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07854079502288977, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5564172398146081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9540225959047204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24981131998845782, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.336703016166371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7221736246306742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38474373249179183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1738899253629413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9776368345978724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3863531982503092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3100003245937364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0260016825228195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7938278643551206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0191985408227038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.801629208186676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44413352393136735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6694992746218134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8232110086069455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7700685640421261, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5439814666252585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4790551530193747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5259692301854557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.823961315697088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1738207870100827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9114032270775405, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.004622790834327706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.578126917674833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.253643036551345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911092125525714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38553383751885684, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6996875268435976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38474373249179183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6244664527010428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3880376779735872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.125222530609577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7502146748953337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8864243946950401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5324823179779642, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23492680854830006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.275233399376814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.823961315697088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4871789064492037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.674147710771548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6741649994838551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9723328623414299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.220290061991607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.451063837640199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3863531982503092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5259394227322751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5324823179779642, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3215597652036193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9213234409836792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1832199770111771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7468269029052692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07134222939231151, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6741649994838551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.208068324440816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9404852864198328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16476795347674056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8508323453351324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4381796933744788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7991754877344304, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8858618582142876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7525914597457498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6741649994838551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0283953475563532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2172499522816063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7863885701510331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338359703707091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2614729559451643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570707179411799, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7625307054763351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7221736246306742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.706714344247501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1467709524266063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5090792561733075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.029683689825404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.018032695881795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.342749970219473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.661644406453611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2759402223967977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6418473871329728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7835155088239694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1300918136143165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4549655395187593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3429552665857538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9083038997721022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1420517653976772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5421992276312393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9535317477186172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.044380948670817766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9182600681532435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7383457870283936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8852254455957995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2731158370006374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.254083647454418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10084788522227844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4401753154825585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6123213228992241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5677886778891748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0640037702056826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3125366566343174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0412608731414692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7383457870283936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2461778473558494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6745162774090088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5394055520082871, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14901532524252592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.823961315697088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5525939393183734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8963164738557972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.840268554010514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9276763063090665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7153381570574466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.470774240572077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0855577142904638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.411274596813761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23933266763462835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2306337204431808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.043169837571554306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0118967878924237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1601027138632967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6928298336846257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33776670698172495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.411274596813761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.044102579148929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.706714344247501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1468902937284515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.866246897560383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8811326757248659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24698402068873285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3190794786644977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18899661373393717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852937272005449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8929836447932304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07902198010155012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4565676124572147, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.661603091453881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.766050654324737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.706714344247501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1467709524266063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24614176030088586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6534435063182473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.499148318759997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.181368065458043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11794433408089644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.253643036551345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6729296792460164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6624049084309314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9276763063090665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1595156257653969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5047452858730221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.878894521681982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6502473343966221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44413352393136735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6278210953065726, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2026690402526716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5449662006963878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4670154933609737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1310393138942785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7910608485788233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2691553535370588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519600696772238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3483692688052826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0835641853720366, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4159384094538354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.882929970337543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.004622790834327706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19386089004886908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28461715987194036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03931837104460545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9276763063090665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8279490016994575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07781473377673254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31808202087728227, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9285688649717083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3002765099610826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9230833078875962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.216752914686928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26735205984570803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6806813674134774, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3627104494113595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5961743479487045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8584115972960074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.639141407560813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685425142368064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5436896721077371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22241251938163198, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2436583242644175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5979809999417047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3762283872415616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1738899253629413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2182562046351824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.260962894613003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3466353267265801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22056390560201966, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3380231903695325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4043962209644105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664815810564983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5496867440188212, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3393560433606853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4167105621871223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7508511389448942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2429004461964971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6954754328350743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2691553535370588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911092125525714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6337863009592906, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3713281528311265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2580582868143413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.706714344247501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.048931184332565936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1662397277759728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.666723906159663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.138681453949413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07781473377673254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9788699600059046, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6741649994838551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9571081592494219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5391137141096305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8705930916836351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8176028737208927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8888756472566468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6946801560805742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5956222234566038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44413352393136735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3713281528311265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17491246914949143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29522220801161225, enabled: true}
  - id: 9984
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
      - {innovation: 0, source: 0, target: 5, weight: 2.5391137141096305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8176028737208927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13457573548945367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1053103583640933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.034660874497616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6745162774090088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0209668743919744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4175291168807631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3003563729491014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1019509109904866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5257426843661845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8508323453351324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.001684666485323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2576416945951043, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3393560433606853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5449662006963878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14339810686528692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2691553535370588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3027575321659954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7251381906569652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0835641853720366, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4730563076778087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2940791484490826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44413352393136735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9565618624444512, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7880312384526165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0817662675851896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8479176075060448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.048931184332565936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3713281528311265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.706714344247501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.090755722926518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2527615844849527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24049955942046314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1966905317354497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38474373249179183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8144671916173354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3054859317790883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3863531982503092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7136445297216821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5061065966085344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.484615947498194, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3059307661309556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9339534725145724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9433289943771381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07902198010155012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9285688649717083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3002765099610826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7761312719987195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3533348421279618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2691553535370588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26735205984570803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6806813674134774, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3142045367917183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3058264831343808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9230833078875962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5568352094674034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43268219035109695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3735091964029531, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.661644406453611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2089934605205524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14339810686528692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6031381916819608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5097774218335287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.210606187300419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5052724933223223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7383457870283936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5081340705421773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.553677709173697, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3362534380869424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8873742628577904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9473331365250943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3154616441328101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6996875268435976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.015951751964772887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.913331960835584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9159423202653758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4291494283682908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.823961315697088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960258216356858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1004400280485993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5294452319407386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1110207975696265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.74543773161226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6325171652593715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8617916665902035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2691553535370588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6516487882439566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5377294767466129, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.514044707916953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3125366566343174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6338715122638297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0868605082722946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1255742181108097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3346889648352904, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 1
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9860
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4565378486541931, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5365905598724615, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4547105275041847, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.775353477477756, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.13847896122480685, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
champion:
  fitness: 10
  generation: 1
  genome:
    id: 112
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8877038049871284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1338899076829021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1637780558236379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5487061991490052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9537685083021894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7824408118878028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.090183239324322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5431207901170816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2907399645127664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11911416286794418, enabled: true}
history:
  - [0, 3.0415918442928525, 0.0352115628122302, 0.3057162797439417, 0, 52, 1, 6, 10, 0]
  - [1, 10, 0.13373570039628638, 1.0371737470545261, 0, 112, 1, 6, 10, 0]
  - [2, 10, 0.18094242807920438, 1.0937634834700587, 0, 200, 1, 6, 10, 0]
  - [3, 10, 0.10813294159424061, 0.9967281001641854, 0, 300, 1, 6, 10, 0]
  - [4, 10, 0.10930834203679658, 0.9962369240314412, 0, 400, 1, 6, 10, 0]
  - [5, 10, 0.10026658812793324, 0.9949636903719099, 0, 500, 1, 6, 10, 0]
  - [6, 10, 0.12267087490355594, 1.0107194166449933, 0, 600, 1, 6, 10, 0]
  - [7, 10, 0.1187037069699728, 0.9996095845715922, 0, 700, 1, 6, 10, 0]
  - [8, 10, 0.1399054889302991, 1.0152265940227077, 0, 800, 2, 6, 10, 0]
  - [9, 10, 0.2438588182235171, 1.2356723106922318, 0, 900, 2, 6, 10, 0]
  - [10, 10, 0.19080348616086631, 1.1110848815809233, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.15043783921733447, 1.0217510970923134, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 0.2634501114994551, 1.2000530994556597, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.18588010580828407, 1.0199442274134902, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 10, 0.4580890386376538, 1.5735213648452717, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.39340419070502963, 1.3935262713448955, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.33684359227880917, 1.3068113537141348, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.3263723459756782, 1.2231338154559221, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.3505738705690121, 1.3050247599782498, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.47974315368492176, 1.589774027316333, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5216366808253021, 1.5965890458893282, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.8173032994246351, 2.3501473960330137, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.6443866347840634, 1.852540984906025, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5129777242950712, 1.6074508396367753, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 10, 0.41315322209690714, 1.530291604619461, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.6121765615261393, 1.8002526506713172, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 0.3867587634062428, 1.4578139295891803, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 0.36013636551467504, 1.219106014841712, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.5345580006520506, 1.5238518335815512, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.3444150006839243, 1.2486980097596299, 0, 2900, 1, 6, 10.01, 0.01]
  - [30, 10, 0.5171793870041661, 1.6892405127175838, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.48256763815966686, 1.5246236045809733, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 0.5716578610562664, 1.5550799182330655, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.548635842839611, 1.806097110110806, 0, 3300, 2, 6, 10.01, 0.01]
  - [34, 10, 0.4707250479553287, 1.5490159386385334, 0, 3400, 2, 6, 10.09, 0.07]
  - [35, 10, 0.3122545212424631, 1.354794359873759, 0, 3500, 1, 6, 10.13, 0.12]
  - [36, 10, 0.5613276474492224, 1.6569043298026225, 0, 3600, 1, 6, 9.95, 0.03]
  - [37, 10, 0.527360433922973, 1.5984440047261474, 0, 3700, 1, 6, 9.8, 0.01]
  - [38, 10, 0.4838053258174554, 1.4564778922881016, 0, 3800, 2, 6, 9.84, 0.06]
  - [39, 10, 0.3440567873170247, 1.3221543120316888, 0, 3900, 2, 6, 9.88, 0.08]
  - [40, 10, 1.0075573537330638, 2.1111971171891546, 0, 4000, 2, 6, 9.97, 0]
  - [41, 10, 0.6519442604556416, 1.9688929612897001, 0, 4100, 2, 6, 10, 0]
  - [42, 9.623941589331015, 0.2846114829077344, 1.1930520633102915, 0, 4245, 2, 6, 10, 0]
  - [43, 9.623941589331015, 0.2070600459385398, 1.0568281104333224, 0, 4300, 1, 6, 10, 0]
  - [44, 9.623941589331015, 0.3626388978654536, 1.4934605265066299, 0, 4400, 1, 6, 10, 0]
  - [45, 9.623941589331015, 0.4558254876611861, 1.5451606301103251, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.4913336065953008, 1.753056521727193, 0, 4659, 1, 6, 10, 0]
  - [47, 10, 0.16690274460875032, 1.02825494272106, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 0.4953610060171308, 1.6992499373109187, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.5470753581699372, 1.5484907402992385, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.33563325482978795, 1.2887594652997025, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.44548471286896335, 1.3212261664839482, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.5470485787680535, 1.8520938395283975, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.570061080832129, 1.5563423381132215, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.4382261318635402, 1.3577980236614668, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.4588481132578653, 1.52471906274332, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.4311106772791872, 1.5714373936279002, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 0.4110715073281039, 1.3987022147298251, 0, 5700, 1, 6, 10.01, 0.01]
  - [58, 10, 0.7617664909500896, 1.8844186518837054, 0, 5800, 2, 6, 10.01, 0.01]
  - [59, 10, 0.5116235259992442, 1.4319732375203378, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 0.3017480949415736, 1.1934877413559404, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 0.37568960141798047, 1.370534177874384, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.3429140929653224, 1.4758461435601136, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 0.3171703335653318, 1.2604617052906937, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 0.36174546882791764, 1.4110733790890349, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 0.5107494423608959, 1.6978295805787733, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 0.47193170068933754, 1.627054768882597, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 0.5433280842325943, 1.8889976927143308, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 0.5840516083259508, 1.7991495058802693, 0, 6800, 3, 6, 10.01, 0.01]
  - [69, 10, 0.837646785694005, 2.327976228013857, 0, 6900, 3, 6, 10, 0]
  - [70, 10, 0.6706357080818267, 2.0805715353111713, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 0.21725692123862728, 1.2528635906249659, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 0.5381418565216632, 1.8553157847107724, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 0.24969537465601102, 1.2271782563604738, 0, 7300, 1, 6, 10.01, 0.01]
  - [74, 10, 0.6635934547356317, 2.150924663892085, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 0.45744751089900276, 1.598634536548041, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 0.3573543103239607, 1.619920709963831, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 1.4133656631243634, 3.0307646773129573, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 0.728242794337511, 1.9964486227221834, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.8130918611237186, 1.9319470667376486, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 0.5921948741531778, 1.7354875000595493, 0, 8000, 1, 6, 10.01, 0.01]
  - [81, 10, 0.6446815206864729, 1.7798057926529998, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.374912441308365, 1.2708440961097913, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 0.5582015047671591, 1.6093607749747834, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 0.5919789416781186, 1.7043209586088275, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 0.8164048157490161, 2.1492438967651486, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 0.6848032237159509, 2.0807347094743984, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 0.553346250330289, 1.7521528681100846, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 0.5825296562209973, 1.7565539011159432, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 0.5321021786198823, 1.5130771645754792, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 0.6978622624791514, 1.7504472182911388, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 0.7624464423536019, 1.6481998059234437, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 0.6733961171665348, 1.961764257471801, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 0.9540245958255353, 2.3520342325808983, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 0.7404638236419748, 1.8444002853629973, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.5704989896144523, 1.7148256502835117, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 0.7887485580432444, 1.7552754872863956, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 0.5958601220953046, 1.5857995166109993, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 0.9306392090163068, 2.173992246914851, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 2bba024836721a23
