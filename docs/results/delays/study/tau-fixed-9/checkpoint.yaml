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

rng: 12008816230438106312 11935573871997871690 18068235734417882399 10264801793352584488 16976721195566057830 12722225661955849719 2103634764972225631 1461995951059060074 765202318693635750 15711605923489203994 2911237644567650888 18155462683327862114 3652425149560838258 9586930583835238444 9066719699951923795 8790482424585195156 13768265655290686504 329432290740433977 14011253114024528882 7715970166190267877 15209561474492355310 5162677865384164333 1557727261987818205 11703971337164684687 651259894045669102 5689714412669310729 2643862941987385987 4212069592066780332 798012780899354690 15113786506189032271 18419485985748476452 17341340187307348577 9343595385026747972 10325321535040232721 8794508466631636874 8391356261728622222 4540604552523005403 13711171692068926338 16326889897192950497 4649780311479136816 4105221712690463298 7444908707179648105 7466232317287631660 4066134726189685695 785221092056504144 16660678577474305491 16495218174901762145 17463137255919762852 18102285063892819523 4789470157820121389 9533100515813967004 15672044660651617692 8850354501790202188 1659483625243564500 14227916703165857748 17910460717626863078 14207033989971894998 10663888519894882200 12700209199407133048 16157298597184949888 5946176957597354027 5589672142615617089 9716681695130639439 12794028362336718829 14356350128286846002 2306668285053142283 17997459804341176099 8535566489521387025 12878688777470116762 15401764947586090728 9643552461124005472 9717773173757148462 7476857029767614761 16700561498724994849 13778097348720691103 14181432132851346938 183007115999160992 13673059785736563363 15944920755893777964 7874824431088995451 6869887142506003760 1556436257306979012 8706988764619027794 4602066113445049640 2522020366104187974 6385183987831718456 18186706635960139869 10124797182602561279 9502001248663817810 2917192475420320467 6213916682463453861 14536109454035598221 15223946973615445302 17755396247813462107 11878122239962523080 16214103232277494270 12520176158306732943 15846243688797897439 283913776341765962 14097138509755336250 7735411842690975174 913530125600843713 2738823245869673697 15419120282032379303 3180831656390038255 11067576958700278287 3689399600210706639 16416727570854386325 17998637122613731493 7100711892221442682 17105149714318631710 3920189273482807180 6036403420930307088 5461531573329928994 16924191071027878784 18205830243272700329 14941423986251864554 13683706737146976622 3359847647717871372 5879303492703238075 9298195009728057944 8087656420895189667 12861824456318939759 14750269605482478985 9934899999953208119 15797341446433329418 17759380051192961937 6500911700447403638 11017638504535715347 6160421198176951587 15910019870641561213 15569503577410681025 12920697520063384543 6548406415671009645 9365513707133877933 17831726049271036127 12947093840619499378 3146595678402148196 3385638604868559010 10832859644877676782 17480909058841380815 12071061591229999306 17036470776794474860 14628341588591986855 9709349532087771984 9038884792741696332 11624615517934347942 11614812164750577679 2633034180356034562 3068358040393040315 3252587750533921232 4173620464205932755 5067848618589971214 5880840225993528760 14376747571017226607 6873150558723039784 2336961281233603156 14979236519132195386 7203138588601829823 5935950461651772329 8680842109294962723 2910459997327026767 7088692956811174909 16119558959263567679 9692073787800422197 16527570665108813353 2856258308258222363 6951211940198215465 13241042710389489151 13512551841371722131 3437877329603610430 2736913956922468563 3732333872760120238 11177485791100933262 1365444815955941541 9485709096425971042 15926177696438718701 17822996700316572141 4956240759379130128 10332537383579339149 12872916700761813407 3165762249525202125 8249289491189233213 11060450999294488818 6883759500148478645 12963419438285945836 13408407151808190832 17960547893257898906 5357036214028738835 9406158291622047862 12417208954879960282 18212725071676791394 4798056608796495821 2885906607719702980 16821290448038513157 5683448493584411124 11689828217000969714 14245486967029324381 6648456313924675624 11339111156077036057 720233199734385060 2923960808104032419 9520287670984310012 16307057202098936806 1658033991666878084 6950579556164812263 15741874439506137962 2902175668305676023 8042075663949701843 15334183554704935593 11352790610299347143 11980222705005459851 1272700844814607721 14880289340505728081 10899991690410238203 5683528863951166458 7305334346325513407 9630156680891204502 914311112210585773 7351704892650955168 13169960518735751052 10227406262673678146 10731017987290939931 12323058463669482553 17029090962327936456 11437631883650384409 2770940930851565887 4106082675512800838 11764117808845327456 10499836316877181128 8817657126546829045 5726955839049126400 17871144000299939842 14310350615462690867 9285938579926497626 12167624847511790061 17803645669374454510 15334444891277321241 6084926854112370474 15512242593906925847 13863417728998168900 2553297435036881980 8787214635692277690 3322732108892146379 17549332060122482619 16171483717075133721 10902305846531549846 1284184611036558000 3887447474683106692 552991991196752555 13623015575719500252 11654681628953960446 64581346730283391 5680141880707151216 8826952462592098511 5287203399265209144 16815563040719631456 546340037866337203 4234391762158402748 9375752678668432401 16107903158414377464 18432976867477208932 16024162867029626833 3651855277496613334 3902123367132104890 15715199166442091393 7047716469749262248 1807463675396320272 4439445366075881013 10963974844537988306 4299902013772143560 7960771925113169103 5192698600522570484 15165048537047502495 16887278725344944484 5386906347252661823 11261349566952177363 11104581760929578937 6451255976381777015 2443746185033858906 10965878549562594495 1413389114086280437 795832369763519513 15479683296754654507 6509053916723385072 10420215459699161632 3415285192026401832 5535034607490451126 13060341463242467824 1140267875997385980 13417343503547340461 3150513990812259991 1232133423243246505 2295477548232322032 15871840253754979152 1575990788163569297 424637259691422024 8515884979357182443 1233491114230290605 10649106638569988464 15753856240410185940 13873185533225131514 11409894059207394781 6220979045673155885 2873776479181645325 10669876819586997065 9921453847653869794 17608172219556170002 3772500661041795831 14685229059153322150 10750397917633952671 5847169486065260620 149
next_genome_id: 10100
next_species_id: 159
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 14, 30], [9, 6, 21], [10, 6, 23], [11, 5, 25], [12, 6, 27], [13, 5, 29], [14, 5, 31], [15, 7, 33]]
  splits: [[1, 6, 12], [1, 7, 15], [2, 5, 11], [3, 5, 13], [3, 6, 10], [4, 5, 14], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1153755032043296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2701089064704848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6897745374324906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.704405932394216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6685669898490156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.017978196728707152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2192906096546037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8277324635942525, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3088055597394433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7332318162756023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9437994754712253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.704405932394216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.869293639072771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.005348416400986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4616347583027154, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0850430116361185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08164565673713065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5758454420389411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2192906096546037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20330670320929067, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1153755032043296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2701089064704848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7103262549706622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.704405932394216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.560865497270317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20359597161183915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3291805941651418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9595831259157391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48263935614708275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5758454420389411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3282415159782358, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0685891167255798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2516227107695908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4752534220678054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.945238466138139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6324268991296558, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12504480007731256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5567683027984258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2185485522566423, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3187275513718957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.238860659302008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4271563465486536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8199970084762623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6096419041282215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01242476301852355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33502593197123276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.217889173441533, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06208675303369354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4273802956678043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8690471642401154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10123612930717218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9680812464389641, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.500212927897888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6429385273960597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4887293917165082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5672284222183097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6609120978466954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9841251064620318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3128618573760451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7538475199729593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9137316155830717, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7100976830788746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.053781884485188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5693009953686441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3618818256240427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1631271637475793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23610401632838285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6728269445972477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6733835408950305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2302024426790463, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3187275513718957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4751918311055443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2743632077680356, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5118763355510905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4244034385274076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6240683833141466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.053781884485188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20533972095406733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25680674554294347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.775243930736412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5822932235447993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.473929004281367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3128618573760451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4273802956678043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.395761802377428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8747732553082395, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5614844229128475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.362807982247299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.053781884485188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0557659407722964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20533972095406733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25680674554294347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1631271637475793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6064833864818364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3128618573760451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4273802956678043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7609512718909666, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9498548819188817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7458734818882888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20533972095406733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9172859190470752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.025154161781645923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8772449041179867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8723223164117252, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7122326265448202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3858218155965137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20533972095406733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8903739996746025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1631271637475793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.668088179670969, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.034083279305812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2973878042504378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.705647309483409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.616693500578797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7515517467767072, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.601882193481533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20533972095406733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8323584507793638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9380245320528722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9685588859438523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.878977364025803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.397058696734893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3128618573760451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4273802956678043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2302024426790463, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.649243721701138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.053781884485188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.022085882752699765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25680674554294347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6187272325296697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6726378857936453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.811211687761653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4273802956678043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2302024426790463, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7187828399419716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3187275513718957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06205180278387615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.446182167206466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.027398321683744342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.003491481561135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.447412835212311, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.053781884485188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9822457191696669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7206975698339076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.276463429329717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1631271637475793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9685588859438523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.100613583568016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4979986285411573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7387920461295097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.130071788017304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2302024426790463, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3187275513718957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7158155190362794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0883205507891476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6138223090313741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02062313228080276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2605063113953023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.851667185286238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3067027396389204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1595042072670134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.771395041745103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2336965848146663, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9545211417752235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.045805151706561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3187275513718957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9190974987689108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35134555093421194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4173737596709829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.248659482441678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3348888372009609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9447734524455389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5362727906302017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0149372022007972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48963364303523144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25502778962610906, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4609442769137275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09333152616766327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4703022424457792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4072098929948162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9026901940796048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0824450688632292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.20843106137605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.413664504457051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5109168954904291, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3824885149055448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9559293664910379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1996521322618539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.278472846574628, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3076230173023795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38124290840679664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.837007044208607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5491518291161261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02971642290817536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8848639095262145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0824450688632292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4604409593826848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34117047880471113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30056290669919883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.097556211231028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20201946659665926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.173688172533086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.278472846574628, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3324351833531965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37463483170652134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4258067437682684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4703022424457792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5491518291161261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9026901940796048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34984880573912125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7817190600753796, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.20843106137605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4001902806521874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.413664504457051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30056290669919883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3824885149055448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4711391585322349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3044509537526925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.278472846574628, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.149166401458305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5845515718854353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8377382884048001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6530734841412913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06951715476024647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.928983963020993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3177784495881375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1856981711869672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4687646660193463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4782023956725026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21260646944476924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40667673363116563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.814493907458137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.199172696757527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1856981711869672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4687646660193463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.601601857926976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9276177407129949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5502999297602864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24225952753932053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.493012176352156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7645155355013051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16494913469026196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4664328113031475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8112300188835828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14096237090636332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2743916522247384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5368822229206427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5326751260836522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6368127392084677, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3324351833531965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2490584298356502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5571159746761787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05090787393712881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9026901940796048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8196952198538243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1744923376693415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.413664504457051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0149372022007972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48963364303523144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5188490452527936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.278472846574628, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3437227942155707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3324351833531965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4703022424457792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5491518291161261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7933219379088714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0824450688632292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.351180329934258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.039222902724446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.181288378219764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30056290669919883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3824885149055448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4711391585322349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1996521322618539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23460892597941577, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15458332844313727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10603916496057178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.751995965652236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16839018897584193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16494913469026196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14096237090636332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24846712521547684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6720070948538887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5155675659654102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9046981450876141, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9062533890757669, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9276177407129949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.286906673491843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24225952753932053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.751995965652236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16494913469026196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.354392627479455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0881691605587781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14096237090636332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24846712521547684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.016596000598672826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.381420061802599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0992016784103387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47445869524242124, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0023993247418067354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6501246358064217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0635299444179744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7880631349951517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11425129949779858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21263108710002404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9120999141392341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2462955471979715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6590687103894953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4330241754229642, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5559683434114244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4123229520732273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05242754081680623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.819007246316322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8795661774679764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3808868449047025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5267390050417735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25502778962610906, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752704168060937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6040500699738565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.051437326898619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6689406008157842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267375140525649, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09567422372105111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7411343727587927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4687646660193463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.835642186792944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9381253468538213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0607860410444157, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.059559826772583424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0404166565169355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6108246620516722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8625871006113736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.241260821930054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47815265038082155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8889312210021565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0228152960343717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.054173760035197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7367141964885193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.285152504180817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.717832368798027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4687646660193463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0262327947404821, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6531088627083308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47584794630906013, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2773740681926157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.36838566664355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30056290669919883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3824885149055448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4491682910704022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.922506297361996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3776414544392894, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5502999297602864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6679261631934038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9700997664855564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4664328113031475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22929168551236884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.381420061802599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6931718541184169, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4929618695058444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.714425371974334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44729644958526715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20625321557486012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5464077016417788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1884909285045696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4591954943621488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.317709519217317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7739213265734456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29251540184313696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.105329053799813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.60214007272683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7381456398745696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.150877519370598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1600984787452275, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.647269824165402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.014492336151346374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7825052788717539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0236527917222666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24665477204481978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2693815119415558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6537484622835521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1753672519783698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4405978401257542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1997689017413362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0149372022007972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1855726014715717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5982011269759328, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04739965454352296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061356223353987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5281400084272955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6066714094384584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6801863975771798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1187493678426066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9276177407129949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0643460878656523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9455968421056307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.751995965652236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.872308727227232, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4664328113031475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.215196611119076, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5804211006630817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39615690597993547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6931718541184169, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9180351715799997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9276177407129949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7657968052004782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1010218777884129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.273960496108794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2746171294487698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14096237090636332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24846712521547684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9712727369738334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5494750804178685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48963364303523144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6931718541184169, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1707713179642334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30853515615994764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24924046770269473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3839857544114279, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4103514779039472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9929224770431762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9646244996664626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8801941889596716, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.112509801801285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12468489923395196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6947602054014685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1522706541581436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2233515606366692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2423224165622495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.062303971663075663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6330881190639905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1707713179642334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30853515615994764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2999080506088433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3839857544114279, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5106244716432051, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4103514779039472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9929224770431762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9646244996664626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34190342299615745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1769439720527255, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1707713179642334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6742608064434431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1381577425992284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24924046770269473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0899922999323093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47630396795402796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4103514779039472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9929224770431762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.40846036958382625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9646244996664626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8907685138363919, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8801941889596716, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2247801114388956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4287242002658143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9890697940317081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6868858644872273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.905877245565407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.654495806335508, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.2325430593827065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1727361024444945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44262309559466684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1522706541581436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.028313903482722114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3713936077910851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.009003557856937378, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.18766728446601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.89321302444691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9581376541140847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4167373005888906, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6364143705906601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16295560994829367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.007102320720070665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3687533901536701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47630396795402796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2009359948122608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.233852863567019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.89321302444691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2171026116528711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7106173168466654, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10310023926084266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05648676342994899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.3636270916701045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.122061435427618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7073114346873215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.199381000035658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4365589389652579, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.233852863567019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0835325717207747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24267878442436353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0224754268743874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3687533901536701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3930335476758744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.395321631008759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.50011220740785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.89321302444691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.708972788034032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5370302774729818, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4166248724610441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2247801114388956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4287242002658143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.049882409985844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8222071318712434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3071688709980199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.482030120055154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1206262867919294, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.905877245565407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.674174142401556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7345436434413959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5185609415061025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8390675505981546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1522706541581436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0071796767720196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07295656101854653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8637190494205553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.863788279554949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.728672628941447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.50504939843196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.040569809802784906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20226789993849242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1522706541581436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1016024026049203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5746861677553917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23654547933683812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.373913295791582, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0572993005982827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1038322845373376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0932879425715487, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.231153633561732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5677445759463082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8317465795307575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5195197750592446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4583216716692037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029536787425100353, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0835325717207747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6413066497709, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.5589163425874855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01496648720289949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.018782021226296464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6404427988060735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23700486305003798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9890697940317081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8222071318712434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.905877245565407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39425221210898936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.257863589717489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6032709375279146, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47630396795402796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2916140046545744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.89321302444691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3493249589645364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3675328228824275, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2247801114388956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2803103636375497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9890697940317081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6087589658752135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34863496630910495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1106981586071654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.905877245565407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7703094039986818, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9124558795425379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30853515615994764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8631514933284758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004680232098141168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24924046770269473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6025838029527271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1522706541581436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.868395674428061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40029053036369366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9929224770431762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9646244996664626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8801941889596716, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6054563219715035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24924046770269473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10967137072887523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.744546870527744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0154441502448837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9646244996664626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5043223096917908, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.040569809802784906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8262794275488536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25820411524722775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05125647821136514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11127008603684801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8009847609324279, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5994784844504589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.931251882216531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39074095890119037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.533863635759195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.199927135993568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7347219513333783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6964257157580017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21820619132941627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2858019428777264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9481635023468709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.981904183581899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4093076782169432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1589881154453736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.688840068911376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.022836388380461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.691550354606126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3902601695012656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.708235417872779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36200568368742814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.47598397490393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11723426725238922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5213141854666595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6802752601984258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1340589271697913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.173138491633737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.734533526511234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0312589343114449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.872750116622864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39212092295704337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.541841475817316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8062029544535855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.127293763495783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6998779936789329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15876958637382463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.718284170137502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2415375082905733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6268932563433913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.431786357475374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24978279981399076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6749047692674729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1159794018355775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.564381068356811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7943970748620535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9770184019674373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.610411061253896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.027018651914336445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1579795316173969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10472816865199688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8357989135425085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741111529218032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7513647963044573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03374907187656858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30946412348859087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5403618176234088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.01324532339577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6014070752522939, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2098897642077626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8636184379004397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9574482624245184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5134040166071614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8625012747590721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22215764200862687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.613579012230431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6102275657916695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4918466749249286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4761427991929224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3587831116395603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2594872748861383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09986526246088623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22995570380095814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5307882452799613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12301960800127643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0190952711706243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1906667491336429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20476617558140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2259107238827045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4581609097348969, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06880312427197885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8376417625767063, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.792498925549166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5421454962912726, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2642868332620902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37222225150156046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.883452958271477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6768372308391577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.440833129480678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02151605569459114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5189819544905463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0893240096223855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0938477747525166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1962140522985494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2791038040888394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.56886323000149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7482668179373586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7047467319510703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.047426242967482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3342336921171642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025813132488871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9508844813789825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.684875065282199, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4655877524000078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0092523287022277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.954427369588617, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.40732863045119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6869036512960696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.190368804413442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44114252086323885, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.685471620632799, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.980840462234531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6959948160441816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05737914490027016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.659586835965678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.206398055899722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20774032067137174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.210207283194668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19332413225179979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9247172445112508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6348670599624463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359054811925338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2862250896773644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2672231052437723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3906111724666627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5427944212217763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5776233814521463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1780747303935355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0271202153917969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6771725227049179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25773842788660617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8005352664810426, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.169332495819871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15852488402989656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6255307750294796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31975992254786334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05550964233777125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7613905050636043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4029535779053166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6854675880008834, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3309678045211537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6818281328045592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9422859423783265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.839190643168883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4258556400174325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9207358407490464, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10664061150036219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.464908610355855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03301047871949053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.424965039855672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30865913326728234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1815649776023722, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8940697408076517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.002115012236999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.204654833986111, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.884578280637806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7529000036335747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38240377899219236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46726101220089816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12808550610019753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1728510276028794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5817921391512465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3048266892538527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.156550455380225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.619300541029611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1018930680935852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.884578280637806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1434103141193621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4081075636399669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12808550610019753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8142600726862508, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3048266892538527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.657794545260172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8551744247326334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1266658754364496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7807837152101769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7668730382238693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3373738850761141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38240377899219236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7102999942471404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3529492884580747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3048266892538527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3001817375971232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.156550455380225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04866955909759252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9946239087832138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8820547493556905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21003018595837708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7529000036335747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38240377899219236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12808550610019753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0389868463126075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7461640760509991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.87258776688733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3048266892538527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09304619567486899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.156550455380225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295849741357946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.884578280637806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4542509440583062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3045818019626583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5989802195178486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12808550610019753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.532338629550464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4456037627422424, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17314105742183267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.601319553234752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9564292577240856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7907634160769414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48217595045192974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7529000036335747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38240377899219236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6189314931201181, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6574174950946753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.920303154506823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.8976378494474515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3048266892538527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5455861964564017, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.156550455380225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.615566113249211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.884578280637806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7529000036335747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38240377899219236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12808550610019753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0389868463126075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2601750417014834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6440476388752028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2730460858844892, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10000, 10001, 10002, 10003, 10004]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.155807809022581, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.28979246716954377, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2402562962927381, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3531540669570614, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 109
    best_fitness: 7.404288910044826
    last_improved: 99
    created: 69
    members: [10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.053781884485188, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.20533972095406733, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.25680674554294347, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1631271637475793, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9685588859438523, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3128618573760451, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.4273802956678043, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2302024426790463, enabled: true}
  - id: 140
    best_fitness: 10
    last_improved: 91
    created: 90
    members: [10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10042, 10043, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10058, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10094, 10095]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.859715882125653, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.3078841716436047, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.010835008682688885, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4703022424457792, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6799164172949753, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8281489640790619, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.047219065625288, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0824450688632292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5872645804868348, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.44701169797965845, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.440639469808829, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2597531554694792, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1749312737180775, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0992016784103387, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5878943133224332, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9577761165080739, enabled: true}
  - id: 151
    best_fitness: 9.5694817370433
    last_improved: 98
    created: 98
    members: [10057, 10059]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5230371268800644, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.09332131809386895, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.032658533318626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1062108584205093, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8243886746762723, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 152
    best_fitness: 6.151947325446111
    last_improved: 99
    created: 98
    members: [10044, 10093, 10096, 10097, 10098, 10099]
    representative:
      id: 9959
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3546826341812372, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5376225147837037, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.2859699942158898, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.0561990026109645, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4208049624421655, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9138856733868641, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7842613933723115, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4742314498619363, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.276431012871503, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 155
    best_fitness: 2.5907590048359412
    last_improved: 99
    created: 99
    members: [10068, 10071, 10074, 10078, 10080, 10082, 10085, 10086, 10088, 10091, 10092]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.156550455380225, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.884578280637806, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7529000036335747, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.38240377899219236, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12808550610019753, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0389868463126075, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3048266892538527, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 156
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10021]
    representative:
      id: 10021
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9545211417752235, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.045805151706561, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.3187275513718957, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9190974987689108, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.35134555093421194, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4173737596709829, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.248659482441678, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3348888372009609, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10033, 10041, 10073, 10077, 10081, 10083, 10084, 10087, 10090]
    representative:
      id: 10033
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.0023993247418067354, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6501246358064217, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.0635299444179744, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7880631349951517, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11425129949779858, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.21263108710002404, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9120999141392341, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2462955471979715, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6590687103894953, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4330241754229642, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10069, 10070, 10072, 10075, 10076, 10079, 10089]
    representative:
      id: 10069
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.533863635759195, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.199927135993568, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7347219513333783, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6964257157580017, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.21820619132941627, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2858019428777264, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9481635023468709, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 336
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.319229220203659, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1507436172993165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2639509842163998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076395539391037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287871304099927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09694081449664682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34307562686999654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3627299675607538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6932943184656458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40977306376969214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7141669134151498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21621397181897417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04895123682546365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.022347120527032693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5604215031620035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9074460977300336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17431126310270983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11044981292398681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2447877252627195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7478146906027457, enabled: true}
history:
  - [0, 0.5791517265799395, 0.015250856385531324, 0.07805935417924637, 0, 75, 3, 6, 20, 0]
  - [1, 0.5791517265799395, 0.014140801961614017, 0.07407580343030788, 0, 100, 6, 6, 20, 0]
  - [2, 0.972252553863213, 0.02330371050664747, 0.11874821075477267, 0, 256, 7, 6, 20.01, 0.01]
  - [3, 10, 0.1635747883763578, 1.0155039602399378, 0, 336, 4, 6, 20, 0]
  - [4, 10, 0.16619772681416445, 1.0574972041131698, 0, 420, 1, 6, 20, 0]
  - [5, 10, 0.2139579349752215, 1.1112141068263839, 0, 500, 1, 6, 20, 0]
  - [6, 10, 0.22039574818558286, 1.0712576324503416, 0, 600, 1, 6, 20, 0]
  - [7, 10, 0.39954740744048467, 1.5024579783291598, 0, 700, 1, 6, 20, 0]
  - [8, 10, 0.302467317111204, 1.2322163838717688, 0, 800, 4, 6, 20, 0]
  - [9, 10, 0.23009690066651053, 1.1427473076197492, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.28311152576225235, 1.4121604548835514, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 0.33466692201294485, 1.354856883642263, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 0.35931210884369436, 1.2119244008975618, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.520572112305747, 1.6588805766952492, 0, 1300, 4, 6, 20, 0]
  - [14, 10, 0.4784348862928074, 1.6954650554084059, 0, 1400, 5, 6, 20, 0]
  - [15, 10, 0.4626194280528743, 1.5557159762299377, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 0.4125594623170533, 1.4518364758843552, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.4877873189961187, 1.7457708749948626, 0, 1700, 7, 6, 20.01, 0.01]
  - [18, 10, 0.6257592876271072, 1.6627882491122914, 0, 1800, 9, 6, 20, 0]
  - [19, 10, 0.6281491998373913, 1.6349072096840929, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 0.7315298931819995, 1.892200984234436, 0, 2000, 11, 6, 20.01, 0.01]
  - [21, 10, 0.43309088925760686, 1.433007657716275, 0, 2100, 6, 6, 20.03, 0.03]
  - [22, 10, 1.0347769838269358, 2.0719530841631824, 0, 2200, 7, 6, 20.22, 0.17]
  - [23, 10, 0.5249686361349718, 1.6954962470913513, 0, 2300, 7, 6, 20.48, 0.43]
  - [24, 10, 0.9223490410708756, 2.316884878182001, 0, 2400, 7, 6, 20.06, 0.07]
  - [25, 10, 1.118521269209241, 2.478277083325399, 0, 2500, 6, 6, 20.02, 0.04]
  - [26, 10, 1.8114725919916186, 3.169238401851398, 0, 2619, 4, 6, 20, 0]
  - [27, 10, 1.6730197529737678, 3.182591839382619, 0, 2710, 3, 6, 20, 0]
  - [28, 10, 1.4152538910272063, 2.916376308893079, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.4960663084697432, 2.9384249745017104, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 0.8903544421306586, 2.348144301512509, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.1001977961128009, 2.422812223604359, 0, 3100, 3, 6, 20, 0]
  - [32, 10, 0.8984426332594622, 2.1806864899620315, 0, 3200, 3, 6, 20, 0]
  - [33, 10, 0.5242478420651446, 1.7501698579903342, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 0.8319598198866994, 2.2025948587932156, 0, 3400, 3, 6, 20, 0]
  - [35, 10, 1.0577021250158112, 2.223738246002226, 0, 3500, 3, 6, 20, 0]
  - [36, 10, 0.9545484503881363, 2.2399352730861155, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.8250909488496275, 2.116986338126306, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.225737137872094, 2.599656909621115, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 0.9499552590690058, 2.1311841242383203, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 0.9209194020347106, 2.058621874820154, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 0.8798413161894998, 2.026737739203947, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 0.7375392360261429, 2.0705781677049644, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 0.6906727173580434, 2.0160970604547517, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 0.8759295689551759, 2.1329283157185546, 0, 4400, 7, 6, 20.01, 0.01]
  - [45, 10, 0.8349938288452775, 2.0031859819831452, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 1.7184547650527768, 3.2404965573782456, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.382220495373251, 2.824250395249108, 0, 4700, 3, 6, 20, 0]
  - [48, 10, 1.1107300555955109, 2.5804766235481127, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.1355643089822842, 2.5969236639977322, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 1.3695979344301517, 2.8346017594875095, 0, 5000, 4, 6, 20.01, 0.01]
  - [51, 10, 1.1410722966807625, 2.5931960682494637, 0, 5100, 5, 6, 20, 0]
  - [52, 10, 1.3648045768532313, 2.83662565089432, 0, 5200, 5, 6, 20, 0]
  - [53, 10, 1.4227135606441923, 2.7235729046396995, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.5155255699151937, 2.719369543004369, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 1.449007981869084, 2.842964412489402, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.1761118842287066, 2.396004399688715, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 1.1769589847538995, 2.476934257533978, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.0316812238426638, 2.3154697450783392, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 0.9494776716336105, 2.3426359587446757, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 0.869233578832803, 2.1053788424498636, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 1.3015548257711087, 2.5358748760193506, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 1.1487066213774613, 2.341950083447397, 0, 6200, 4, 6, 20, 0]
  - [63, 10, 0.8613112948867806, 1.6236080515612619, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 1.0103501302804205, 2.01462221449736, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.0423107654802797, 2.3303510472133913, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 0.9666488479514134, 2.102527617556997, 0, 6600, 4, 6, 20, 0]
  - [67, 10, 1.244137647596757, 2.4127694073896615, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 0.9738959361492229, 2.111687402135226, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 1.0929705279798803, 2.1642943323103143, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 0.8776417484845754, 2.1086889167450598, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.1703761033792126, 2.2607004720035073, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 1.6414808221971413, 2.542483296029727, 0, 7200, 12, 6, 20, 0]
  - [73, 10, 1.5425446704791697, 2.4970790339044258, 0, 7300, 12, 6, 20, 0]
  - [74, 10, 1.639927268214116, 2.7340672859835293, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 1.5115025694705064, 2.5052460037004356, 0, 7509, 9, 6, 20, 0]
  - [76, 10, 2.01589360979311, 2.976293651986469, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.3456964696156595, 3.1450572176228295, 0, 7707, 8, 6, 20, 0]
  - [78, 10, 3.2093246992877478, 3.689081852195934, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.7094082211570396, 3.452464478327392, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 2.3535863741411673, 3.3925069042107348, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 2.8927089635829737, 3.692336822203653, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 2.604177656177456, 3.632757529838236, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 1.7962937552541645, 3.052895516463619, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 2.339138900656298, 3.19552328676697, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 2.298206228417482, 3.2226900861897456, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 2.428382937456266, 3.66136188564735, 0, 8600, 8, 6, 20.01, 0.01]
  - [87, 10, 2.0607986315475277, 3.3579871422963534, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.9823449503144814, 3.3578540111794584, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 2.331098973424229, 3.3795927289033276, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 2.663327981980131, 3.497021431988402, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.3972305766781794, 3.1984538818882835, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.1456054343544078, 3.2969455317694516, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 2.1851168830483303, 3.2880137378556467, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 2.0451683649125845, 3.1987831965561804, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 2.3360778044107047, 3.1230305907443046, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 2.2497927610357435, 3.01044038382144, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.9843695694499275, 2.773247647655307, 0, 9700, 4, 6, 20, 0]
  - [98, 10, 1.6376941610900655, 2.763063438970864, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 2.9422417222688857, 3.365822076701093, 0, 9900, 7, 6, 20, 0]
# checksum fnv1a64 b5b7f15248a61992
