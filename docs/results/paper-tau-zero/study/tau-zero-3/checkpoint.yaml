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

rng: 16945712738947412342 12596079332877046661 8485806885750575638 990986890093918934 6114233429568111897 5949252715956186649 9029062464131852059 6524762364117968889 15952301974831240776 1837046515619802037 1928073788120304500 7826369657724683712 375119575486974487 9254237863197310764 7627233922064801623 11578393620514143132 16051196217543419759 16832287461112158287 11595593890807393753 6466885312940078295 7499541192983303285 17958759478900930473 7891524405114843433 5741513316381735961 122658414301954600 708367201007329591 16241014108126436632 290960540683023695 17215071446776036504 17923086446533711590 14575297055264274501 2076342149018013788 5783640194869583777 4890363128382314550 15367475304453657480 17854550507386526555 11506888752183573218 11175306561011389062 4232569865296901720 10504371682628967191 1143289335050466278 18198034080065130135 14604350502896631219 12010050594965876273 18215878758132602260 7428662486438355699 4843478250581520715 17888182309894998560 15430962847417834941 6109325692718368204 11863196958162243905 10571166895216748946 9371451721458375194 17779427487062582675 8931524031020105602 12500644311678760667 970486505094677438 5847255169197563834 6107087156593334259 17900803415402331276 4921368205959017230 16326047255946479228 9832780811446649909 17014723169292707372 13268441663636746893 3603752068352606157 12417539158097254906 12954824351056290509 1129322573049490434 13719953459801445572 11382980331914068980 8649313818872788311 17978064057837888440 2626275788233309420 6784371992343530352 4634762454891825782 8251600249320580737 12185741109550084543 11776037693746267379 16918749481429732547 8764655790596520069 18389626786789854254 7871060650729050654 12227718221352734160 251676787791929280 18203594680911776693 18413332471486063051 2270144059180163735 905934356530607322 6460191166672286178 14068083991802071221 841708129613501738 9567086545198768374 2000113887309596514 17331919052909502841 13468118659437655130 8099069601892561877 18218776414248330452 2816563770938233705 6973449220295840478 14249825943516080095 11029967918477931807 10304194483092049261 9014682213306450057 15390236854230959625 10587021369130018268 10833539547512109732 13901277535415274001 7748115763751888887 18121941702875383780 12212235341431940370 940137088297384526 14603454140711045884 7647926845589059543 13523491552992738741 5494997035292911364 14282124778272174709 16833412044724714769 81548347473659595 5385285737528583071 18143515887155484243 461764520993985139 10435868318887697310 8389532243289168673 12373931750064921755 5071385098321147455 2173644625764835962 13453047700182877236 1641224587103513418 5127919504480121366 9648138327371937610 6260177734454987484 3480878311035290894 14935823011241694625 15646520719048271685 2549150440598238473 5883473736651217565 11707130650824781447 11904773693956987793 9470714109556079065 4534912528881146219 14472411474970898629 11949437475336794612 16402208260050049252 3427325565725653258 12362351401777262040 5383633235630710677 3864415192172910233 1122358476582661028 8499924913904100641 1799302400347459382 13522823532996543982 5014167241300181352 6155962211447239652 15529301953395050095 9822040657226101223 7370419920642090726 10133889316513369542 14542021545816960769 12460913739859362315 10987253985479351828 8315082363696348652 506434382233550867 15652622128181570978 7691048896589405145 8461520320085676564 17470485129292660123 7295623732022467552 12520136515800427513 11410987726761093291 10426519656359339772 12594552069290928333 2734712773787982013 7152946128362700456 5310603168110044515 16493892161758309840 5060951947791629611 7938824288738131242 6296247367277875471 5211740833866120981 9349941768053497292 9614713172365077817 7207355784983204513 12624930141499937112 302346316983082259 7815838132893718931 9961477666490569916 724944113784943460 18093767653346748259 14833050233889347258 565863501611134047 11070565451420955754 4310324205058358600 17904216444965647241 9609376720763546292 10446605365211995284 17382439092362812320 2087454325740669528 15362350563245957075 4492399858045175262 6766043663335489054 14604429233619311005 15888255558043234722 9450433963887891079 11414989981770497961 10809162321614970400 14164569345676857236 16881104452943673489 14436964265030608797 15133482671500234219 15364506191152197411 2979737943299438565 17377023389530446227 2293907995124750247 11983058356531559563 1783666782260002551 5110782261968943239 4255027819187369965 685679473980389513 5093135132848100192 9642068350815837679 91870260106068603 13602396084505794701 15734475317191136861 4627974814730144706 12534358156991166029 16888620538758128565 15776749030409545377 17275375712762108703 4267601058938880853 11821800732236292578 8666903224574566430 17235226601634037876 17403322765159409241 769294313367570605 17522169861672704539 7348064689462110839 15293427525164518677 18248700207628400306 2832354381770058532 4314488765603567593 14936088158291283272 9073488011758789857 16785093989612831056 2845025950759268223 2971448228146241268 5055344138897228938 2930603315017623096 13572721632151940212 14127826024016863085 6932870501735062989 11175069271534687893 475459676859626783 9853027527767617404 2913377901078733908 13536216413202778004 13697320838292581979 6835808011139626978 11340571359340879243 14529542268406100702 16040289593451618426 1019387184732714035 5046425844260579602 13862417334337923519 9977310038319854915 3071397591852864629 8319850911598796008 18278627410910244907 4321509772716855829 930909484110273596 1960113269754182821 13323106677281750428 4575317597200766322 5364202948079314578 16094426444272398921 16077360478132129725 3855563221521844488 7159137074660027447 11056601905698742313 6076272347996340183 4278675234081820338 13434433182531725633 15154774259501097439 15852114443537114293 846377621584156644 6196213628345882133 4498286443928531883 16966271958242766283 2556502372316007301 1827303002368175301 16008835083415774637 1943255129419785936 6659776667228578220 10841839909902526949 5901374781087191010 5700404910876622377 12571454210096952442 17585549005037322303 16409987349769021847 11015902154182055634 15700216042499343706 7080251084769943857 9989371100845582635 3375443117527336443 13514833744779529789 17952610801968446973 1251701740953551255 7172581993330221483 9571955873826614547 5876249570717311644 12311335269714578702 10630413825830365532 36
next_genome_id: 10100
next_species_id: 137
threshold: 6
innovations:
  next_node: 10
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21]]
  splits: [[0, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11712543744242876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.858122740880687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.36433018743813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5268768235353252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.264301488883752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2120454986469169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.680140817086334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1724353694612324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.203634160283129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4767811577520185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1929173191277337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5904520654201528, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40891804715914704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.181064933558136, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.858122740880687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3785944732547875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7144125101633656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2120454986469169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.680140817086334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8304182039525974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.561087060365982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40891804715914704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9966836090391733, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6054464670718205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11712543744242876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.205687868445629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9404416158323321, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9526236185972743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949069286401982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8594486085538606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.566919321305738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.298361350817922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5115875995254329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14231612670827343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1576066319228953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9251138520018278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11578977373021729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7348820773312905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6990887144311844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3158894903912113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8719021400210725, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9526236185972743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4493173211758046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6630047381711437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.74927811462967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.061017368042376674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11712543744242876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11578977373021729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5087431992327938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6990887144311844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8634775183898797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4415517523674399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4330339815471296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0710703153013963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5933503586635887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083514662366662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09426354644752556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.925003632771883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0551647804559376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.119798758254759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2051467993862544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47446112269350144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5302595372814152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4330339815471296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.551900334277805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21035017925748906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0223002332168927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2779266637318438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1885938089378367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3525294969881196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7258579297178498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26961626565505237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.999135696121605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.023210630180840797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013365074484406311, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46079094171122614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.680140817086334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.585842033950823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.014900588862773345, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8122279553752226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8935384696566283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.36433018743813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1569533009696642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8870803279690032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.717329180961506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7379166348469508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.380385516312079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3547301553042348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.630501675769647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6575326651019258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.36433018743813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6715502009501062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.31392900908594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9757567780768266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0545401820225413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4866006019758604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.489543536764911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1576066319228953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5631531773794365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07852042681928983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.385953761817507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.207989428109043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6990887144311844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2137947996975298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.181064933558136, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9526236185972743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1885316692583487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1940322493275985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.566919321305738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.145957566125185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4175952402900454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9251138520018278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11578977373021729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5087431992327938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1040915951250323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6990887144311844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5665670531546687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.858122740880687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.264301488883752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2120454986469169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9750566840866786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1724353694612324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5736690388746181, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40891804715914704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.181064933558136, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9526236185972743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1953118847472105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06734893202711123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3577476085626645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.298361350817922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1576066319228953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9251138520018278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11578977373021729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5087431992327938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6990887144311844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1215498865876725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8228631294192068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49387641852229197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.680140817086334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4218616657526143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.254964842502777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5381799160538898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.147124862480024, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9074028292824816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2545051258392772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8334979518478188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11712543744242876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.207484566778329, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.021665602818132346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0314506752447823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3995610887642154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08473962035167026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3340509799635742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.266995930315606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4254052340842909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.221832633529949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3788026659191463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16583762662595264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0880866417996518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22875173662673132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.912716682755026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7098668676752248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.862950154115027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08572694285301163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17016839088256763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9594225825762742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2367979051700443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5552535349770404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16271773131294776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.828370534205714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.046990072277710404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34622541701359844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1811461142170092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19126685440823568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7280652005090659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4790701590563993, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.003173787744420037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1248297092063357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.780536470056677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4456534284500342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5114943587506269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6436848242553277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3264742760033808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5992427461968229, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4818766048427094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3838356060272866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.451097916952899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0778513466765234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45187543818833975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08900532956313756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7442287773803014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1616613901067088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0748142721053384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7639868006192408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3603505306471684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3379036066319947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8191489578649549, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5085791963289097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.146436700695831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6658508058595425, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.160458708591532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4367559133222592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08473962035167026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1524567808703727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6475694189531866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3379036066319947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.472108253049785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3788026659191463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0880866417996518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9812183871536917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.146436700695831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8185767346725716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09172947382741856, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.463695660030665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4367559133222592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2367979051700443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5835056885186662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3379036066319947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.010334317345235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5874192456485923, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.040895653669631465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097842164343582, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8185767346725716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09172947382741856, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.160458708591532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.024540924776976558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4240745397642427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7940245088395566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4254052340842909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.472108253049785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3788026659191463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49371910871994984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.684012032739333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0880866417996518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9812183871536917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8748553231299416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4515390438885569, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12672233953985163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08572694285301163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06516601779537368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13669872843257966, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7744103792010113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.852513571180996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8581207342583346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.828370534205714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3788026659191463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12404509086701015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.046990072277710404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0996647646247943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.0752731518044913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12672233953985163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08572694285301163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08181467494820599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06516601779537368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1279686622435588, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.160458708591532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5549990634102129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4240745397642427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6475694189531866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4140755888522123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.86411471798469, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3788026659191463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16583762662595264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.703646775691233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0880866417996518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9812183871536917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.0091628228124465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7098668676752248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.01750108514769952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12672233953985163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08572694285301163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17094284332041076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06516601779537368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.148486937239256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4367559133222592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2367979051700443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3603505306471684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6257321295005905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.221832633529949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6351741563952198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6293407406755192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.0267079084480333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36433514191685984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6090976474546044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48346239160272003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1279686622435588, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2852596656622985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2852596656622985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01682945662239055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3358061526807896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1059451343016347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6640216919664295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.222005259025201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6606058015639453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6588748826865816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.053736667314977, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0699934016682433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8255114513662277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1329591519352467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3512844071734045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1397181253594826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1839564927105877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3883897353833616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23888844838433954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.333599716675724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2900108822927758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6606058015639453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6853180877455247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6925882206712126, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.219907486483299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4669209075232104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4703593053264725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0563896802461081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1006635735670026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.469558241946821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2265157814350487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2752771124292597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2852596656622985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.188480467096518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1102923078594709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4724992947026496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5229628182743383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2852596656622985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3709761637984506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6341044127995294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7909690173670804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7409639200720812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1077895819031283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.333990928518249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4736003574010204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23468527223675406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8082833001506973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6098297408283251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6008146753805237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.611666612436446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3027128770556162, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9496335693158131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2931465657992377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.349044790660486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3878527618766415, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16849208883967645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24184576091534526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8804771025302771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2404167862221336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3237393132840407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.769025640018196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2229283975464824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.045364548606557406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33968262760867696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4014391205151564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6566280200893333, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16849208883967645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15561622431911626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40544145625624817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2404167862221336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9269129892103125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.010405687789093454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.134495858062441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10687050284857705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1276508579634322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2754492127459857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4014391205151564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7286554340136835, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9378596573966543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.067077720299768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3130736426803178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30564684818928434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0755800789743446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.611666612436446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7950361309221116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0031692453792238895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11083291130522432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4406112588752902, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1077895819031283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27878437535969247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3401158466237955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.333990928518249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6012356645864438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6417353461734598, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3543039805555406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5137199215740602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2138715368157182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8009892244701462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.588446953864284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1416236805283164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7187034769649379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6887167823459093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.715057454033576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7950361309221116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6635590271160752, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46307805156576626, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1515770320465411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.57910302329301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3948620668257872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9140873195071917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4734544821713926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2159045419146484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.844924221245639, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7056899078064305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.325920106559916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7950361309221116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06641054688853859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9384271052860045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4930254699044001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46307805156576626, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3931978187778106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15561622431911626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49685975498108237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0147924189430615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.891634501391063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4139993329624543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4121461587906925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5147054171185579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23898976331691335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3130736426803178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5618283400724369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4640773620618317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.325920106559916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7950361309221116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10152492409351666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6072011388697253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4297591817777541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46307805156576626, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5509850234862477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4619437075531474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9885841119917078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.163131261116762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04649665659753377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5029024660109493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1633310277486393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32918544047107423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.325920106559916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7950361309221116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10152492409351666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3484967822571704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004534014607675219, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46307805156576626, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5509850234862477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9277610921473003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.516566324970798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4378054199010806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6263429202077486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.611666612436446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7950361309221116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10152492409351666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9384271052860045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08244856950702018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07709729838184542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2205429612436913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05213051137792968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3130736426803178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0568330863986746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.333990928518249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3548990838676196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9384271052860045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46307805156576626, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.671459114365469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3053030210510346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6168870792364058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5686152064267453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.611666612436446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7887993222627269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2404167862221336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9125115687489092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.307854445754121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.118534204321506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.987207745487821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.845312645705756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18528294236777815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2754492127459857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4014391205151564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0592398642004413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285991993078765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9904756775084258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.789035893572684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.643604298113841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5239559064312314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.538320348225679, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1682071235836344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7937252909393081, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9688655426193236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.564822537131296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44573675853747385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9682635875202343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3291209146503435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.497564587822084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4095537957941009, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.992031417092833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3225530494543758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5851038591733058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5200954542530294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0930087168823013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.945019038520049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6806086910209189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709664610675748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0473500594104888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6411365111419676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.938722428581032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5248537276162573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4581612618218078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2401779314366945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.497564587822084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8788569156931685, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3548057103781799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47438432154381643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8003199360159883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6128711352095488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3634653602761653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3329895299742125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4097475283508989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7880554633820256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0221141401508427, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3747505242579959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6332070659628071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9199005990250706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6208479306025023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5840539104566971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1454325017624987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5851038591733058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.898422733645339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1225173381784601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5239559064312314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1667292408250769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3830136850643981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8513443459065921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.012076118320018925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9811291584730117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8154585947626578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3291209146503435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11866918215061917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15109430421693443, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.992031417092833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1841656405280268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.686404244661809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5610882124499004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.210120002010599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.789035893572684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08105634531261763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1507457154688918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2828438105445943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8481853820339575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9619544141867182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9688655426193236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.564822537131296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6460169647445877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0149015341504923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3291209146503435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9380613604344816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8788569156931685, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2087513137269679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4877603117174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1269165919816468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.115699898846721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.757853748028311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.662269959737301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3548057103781799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7138381724215437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39323685292131616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8351398463120767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3329895299742125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7880554633820256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3747505242579959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4410863221745853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5840539104566971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3225530494543758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.358648536810746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3346359299773294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8991955670693109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6806086910209189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03632613829057141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2362929583513087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3830136850643981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5572083864873097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5248537276162573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9811291584730117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5163979324422705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6019750210871797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15306932995821754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15109430421693443, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2739854061034577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.252390387572964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8351398463120767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2812088501254273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.611207993729892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12322044384757722, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9199005990250706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3769801285926946, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3458071376196727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9515655397218126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.289493087886438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3329895299742125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.314477007903232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6258848417755336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0405294719514402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.486459730277579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9793739215826642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4313337540152354, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9688655426193236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.874832888305065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6429629051892631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40327416383009473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.843455694276423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3582789699518618, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3807229538188428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7330237536791717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285991993078765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.206109968811577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.789035893572684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8161893779797934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7033963973980727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8481853820339575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3747505242579959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.737231317474394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0149015341504923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3566709874782579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.497564587822084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8510658625446778, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04118732957710797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20461607822506012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9515655397218126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.583651555763635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3329895299742125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5350164850636001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7880554633820256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1273748472420379, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5473089732500378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13048084041896985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15488772937510675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9199005990250706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3548057103781799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9515655397218126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8351398463120767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5272509887211947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18763932367031178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0184925513592096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3747505242579959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9164419063948903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6550133372694569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2558645993415078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9199005990250706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0868290816317687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3548057103781799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051547300170418586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9515655397218126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8351398463120767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1225173381784601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6806086910209189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.602169506640426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1667292408250769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3747505242579959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19971723239144046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9811291584730117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15306932995821754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15109430421693443, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37690629929024067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9532340937541205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11834640091082615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7052441918205845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16666612956379906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4354257102861885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1042327161879497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6327399238905551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6503981043644058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3158425345895593, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9319339033931981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9280487613065039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3924604454084168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4840959521517932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5242171895426626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1312099356044527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2681008160946445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11834640091082615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6263600019774704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4840959521517932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47061252272366305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7985873473158565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.419841331723076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7657478685159145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022414986833855788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10788263555318803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4473622392773042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.317180316976509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1800117912790866, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10523776312784416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4840959521517932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11834640091082615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3921852731834877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528447859929885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09210973876891781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2170407970828683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3200270150938387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8455224677458067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.789703655924494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2485937489056114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.42524319757379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3438528182756289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21719990470254635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5025191025350398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11834640091082615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4141975408830265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.500287220917204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1944033496546602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49089283691282654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4291736460727652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0239931142045196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.255787246662764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2269672450070251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.151191749767788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6175921495094168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.140268755154536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6828344903597965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04565011403917374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8217243825970786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4291736460727652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39489137103541516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.540932007853556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2269672450070251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1547413081934033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3465740946066418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4502790532669763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9412144032597255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6044887732503659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.77895970566892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6869340085656741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0239931142045196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.237120323896363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41690296322319803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5181069249342107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4020500609426536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.151191749767788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6175921495094168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.140268755154536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6828344903597965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07229171993773154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04565011403917374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048498492355129263, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.6629702612203054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3336280484639549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2631801960393392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.255787246662764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2269672450070251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.151191749767788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6401633713425054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.140268755154536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6828344903597965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9139233933167681, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04565011403917374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5982758555079286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.997666005105819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.432635930651259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.132900158138785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6885612226565778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1411168529420055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41925894608618974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.170964093687572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14609960625524443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3737430248645788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3465740946066418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4502790532669763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9143967268515736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9670907527041402, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1380497149206159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9514122489078745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3099689836816831, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5575436993602242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5113013614770585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4845651593415878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41904124200957815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0849853690724161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3707439126976146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3607333859753403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7051250705981627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9956876412749172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7727069192567284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.751238828471534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3628061742837362, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5575436993602242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40253360940016597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8747324638886609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0835674628551677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.460485305459114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3656795151279989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08693988868213154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.369363607428954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4698824272187925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9958214551204048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49579041748656644, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8614459455614687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6403820997310433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3707439126976146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3607333859753403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.372142673625615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8060937375214228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.751238828471534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3069553541546344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8756723274754459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8614459455614687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.731441565951843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.812840473507582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08983413390153605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1263426976134734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3770982255044784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.751238828471534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4723250325565718, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2417104552583189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48399577034847163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3624732833434159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7121742998619924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.573673734935724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.10528587455606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14636646692340083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3660361175626854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7714779509812105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3069553541546344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03157750510693827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6777773244761374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783660038544449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.053258976229501, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.060612258393454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.942321308185309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.460276692742015, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9362966682232051, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5997060200390923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5575436993602242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34759946385433027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6920790061730668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7555986052500119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.677747934468058, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.176292635971299, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43338962278044846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5575436993602242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7514914531648049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2999921364027824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0442752246276927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.907478499138682, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09597004713702612, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3041550119738463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0680003210798645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6201789898386756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24734004941212412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2010954546113854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.560128258313405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05421703939125355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.355920437312072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8223330051376698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.013660868588666886, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06012727425884323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06030156829092914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0680003210798645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7585940766087662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4848179331850479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9835025481571873, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0680003210798645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8137856842371779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42475989451796564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.0044804114627714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0211963511217652, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27672786649071957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9009910508345396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40541577785806754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9623422015171784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5567962140935494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.377947040747892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5493998975466594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4915453454835932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8383259221123625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1003415077196523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0680003210798645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6910834947802991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28565303400558045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6243033822969891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0977771940791838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4620693011082462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3609780011445536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04440654941916633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0680003210798645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10525789962883947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14347968441411812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36347736509220036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8930773163015645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1893451075436818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2184811528179953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7615139949021039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8656648804598702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.050166858587772645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8970848808052815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5610238250326784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
species:
  - id: 104
    best_fitness: 10
    last_improved: 81
    created: 79
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9900
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11712543744242876, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 107
    best_fitness: 10
    last_improved: 96
    created: 80
    members: [10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.160458708591532, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.0896918179492559, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.4240745397642427, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6475694189531866, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4254052340842909, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.472108253049785, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3788026659191463, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.16583762662595264, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.684012032739333, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0880866417996518, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9812183871536917, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7098668676752248, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.01750108514769952, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.12672233953985163, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.08572694285301163, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.06516601779537368, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 97
    created: 81
    members: [10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.219907486483299, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1059451343016347, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0263882993717104, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.23888844838433954, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.333599716675724, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.07397877918323459, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.111167653124582, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.6853180877455247, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.926594571790411, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6925882206712126, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 97
    created: 84
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10076]
    representative:
      id: 9960
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0185994143300636, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0890827235741956, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.629648207389375, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5555479342298187, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2051895496421283, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25465721808848296, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 85
    created: 85
    members: [10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.031668273765858, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.269692687110168, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8111657155076837, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7676331485537143, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.007435936093722, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.329900716309689, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.04186224476653974, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3482384510033842, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8736467925421967, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 127
    best_fitness: 8.674505827156484
    last_improved: 92
    created: 92
    members: [10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11834640091082615, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4840959521517932, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 129
    best_fitness: 6.659229223754214
    last_improved: 93
    created: 93
    members: [10077, 10078, 10079, 10080, 10081]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8143084723173523, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.603696321043007, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.363260322906278, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.131203016335974, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4895836189761444, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.882363696987587, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7991994429196136, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.058525187030002784, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4404509841576215, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0594734418502516, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6044887732503659, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 135
    best_fitness: 9.958475491901053
    last_improved: 97
    created: 96
    members: [10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3069553541546344, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.03157750510693827, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8614459455614687, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3707439126976146, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3607333859753403, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.812840473507582, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.9956876412749172, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.653254801487758, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.9985184044273394, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8297481539137357, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.751238828471534, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6074734967601765, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 452
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2574718925832882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5797194977197566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4427961730338865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1809676978508579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3565108937940673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9643242269119187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.662320294679372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2869341501241265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2912978738983618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16679761347380634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9788929753373944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7302152774520079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2519995266495721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2052641252226418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20308856347451598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9425956884730777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8573026942751829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8039487083798607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5741482709666834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6364610746918191, enabled: true}
history:
  - [0, 8.002244892333254, 0.08002244892333253, 0.79621331365222, 0, 39, 2, 6, 20, 0]
  - [1, 8.491319054957906, 0.3709943931634136, 1.3608076642846472, 0, 176, 5, 6, 20, 0]
  - [2, 8.491319054957906, 0.5915471348790564, 1.4825179500401728, 0, 200, 5, 6, 20, 0]
  - [3, 9.999010248209238, 1.162662469753175, 2.032683356067778, 0, 360, 4, 6, 20, 0]
  - [4, 10, 2.2446429515975326, 2.873300745155462, 0, 452, 4, 6, 20, 0]
  - [5, 10, 2.2993411439520526, 3.2105626751752574, 0, 509, 5, 6, 20, 0]
  - [6, 10, 2.4032077016640794, 3.210283185759484, 0, 600, 8, 6, 20, 0]
  - [7, 10, 2.7549799270031166, 3.2527969322414796, 0, 700, 6, 6, 20, 0]
  - [8, 10, 2.8884476014979, 3.4271606289997076, 0, 800, 5, 6, 20, 0]
  - [9, 10, 3.0554858930887616, 3.599476099959621, 0, 900, 7, 6, 20.01, 0.01]
  - [10, 10, 2.3968901493281836, 3.4611241625271574, 0, 1000, 8, 6, 20.04, 0.03]
  - [11, 10, 2.52067378826403, 3.097500836993405, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 3.4020024002088234, 3.556443391175124, 0, 1200, 8, 6, 20, 0]
  - [13, 10, 3.2141006659780977, 3.6410917343092466, 0, 1300, 10, 6, 20, 0]
  - [14, 10, 3.52709084463611, 3.867993193685495, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 3.017044683779044, 3.3910885842069582, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 3.0424975634202327, 3.406575745192457, 0, 1600, 11, 6, 20, 0]
  - [17, 10, 3.5712640628274124, 3.5554801675220986, 0, 1700, 10, 6, 20, 0]
  - [18, 10, 3.4841115026007436, 3.7314094153419237, 0, 1800, 11, 6, 20, 0]
  - [19, 10, 3.5961332687048913, 3.7084635475075225, 0, 1900, 11, 6, 20, 0]
  - [20, 10, 3.287999761012779, 3.6540217947844855, 0, 2000, 11, 6, 20, 0]
  - [21, 10, 3.6482540807553363, 3.5532173370719686, 0, 2100, 11, 6, 20, 0]
  - [22, 10, 3.128124756413696, 3.2074697632132305, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 2.979601190583083, 3.0209741711636973, 0, 2300, 9, 6, 20, 0]
  - [24, 10, 3.2460476539785605, 3.6283066828948587, 0, 2400, 7, 6, 20.01, 0.01]
  - [25, 10, 3.0063243385174645, 3.5539187859155277, 0, 2500, 5, 6, 20, 0]
  - [26, 10, 2.6439088973300158, 3.0342415595934287, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 2.3559535461951877, 3.117918826741118, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 2.347784646785054, 3.066617730142707, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 2.871877252557053, 3.154021704415919, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 1.9568825307214428, 2.7936939132923633, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 2.516363472442273, 3.1411441376837264, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 2.7284696548841065, 3.3174164940736186, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.309809926650942, 3.153197265916099, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 2.6557203743337694, 3.256811350455576, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 2.7993297617876975, 3.342454273920809, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 2.3483017294753648, 3.269420066671649, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 3.3652859459535605, 3.5923929923601325, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 2.4999790379977025, 3.167729174354413, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 2.8831580103425574, 3.469163284162646, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.9941749653569563, 3.3230100564360816, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 3.0011340629364742, 3.4616514103065286, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 3.1749104227471507, 3.3816408324089307, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 2.679552346147501, 3.2397864074626863, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 3.148813043246313, 3.3577897923210993, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 3.1790357987491267, 3.2679305182276126, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 3.1449918712675315, 3.2940589063541097, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 3.017410195487682, 3.30046711983506, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 2.428695764949786, 3.0494630313567197, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 2.266094418243901, 2.800059820071104, 0, 4900, 7, 6, 20, 0]
  - [50, 10, 2.5649170224106888, 3.0212670621575772, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 2.5088571597510887, 2.9110735721839878, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 2.3050600273265367, 2.71678042974716, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 3.3321836508020475, 3.2908594240293008, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 3.023743112389376, 3.1997780165755727, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 3.034885292461647, 3.247271790149057, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 3.2422806727672486, 3.3902884589267215, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 2.7113742268484464, 3.1054870873726066, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 3.1818484691666757, 3.185155981974262, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 3.2531502480584775, 3.2802866160926865, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 2.975778070452979, 3.0909240086963083, 0, 6000, 3, 6, 20, 0]
  - [61, 10, 2.6370472896929806, 3.0072137105067287, 0, 6100, 3, 6, 20, 0]
  - [62, 10, 2.275550942658441, 2.8895812185881407, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 2.4124289455331978, 2.695980602978732, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 2.565826524647034, 2.833988945791173, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 3.0956950694231664, 2.924894064754068, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 2.810635181749123, 2.66514108386745, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 3.2669138739004455, 3.1219223702060557, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.7198933109824206, 3.2076743830517374, 0, 6800, 6, 6, 20, 0]
  - [69, 10, 2.4654827062269744, 2.8350878743755104, 0, 6900, 6, 6, 20, 0]
  - [70, 10, 2.1780126210317774, 2.7148987329981953, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.5975054476443247, 3.1391222251204467, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.374481884070711, 2.8338840904692013, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 3.0762275086244557, 2.9534080432550516, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 3.0149895171838508, 3.114762314880996, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 3.198199839294483, 3.3476071759120205, 0, 7500, 9, 6, 20, 0]
  - [76, 10, 3.073493521386681, 3.3252178813808437, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.2893709045751036, 2.878485933250395, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 3.0839521873849156, 3.1827585499905515, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 3.0282659461538985, 3.002703435257654, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 2.7540664709480325, 3.0161838364166265, 0, 8000, 14, 6, 20, 0]
  - [81, 10, 2.739252096261494, 2.96006938447319, 0, 8107, 15, 6, 20, 0]
  - [82, 10, 3.1502048876519897, 3.1676150513550176, 0, 8200, 16, 6, 20, 0]
  - [83, 10, 2.902469365816359, 2.696847018754706, 0, 8308, 12, 6, 20, 0]
  - [84, 10, 2.6329663195544457, 2.695471566042156, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 2.60981856065308, 3.173339273062819, 0, 8500, 12, 6, 20, 0]
  - [86, 10, 3.0623811240969623, 3.041630708028896, 0, 8600, 15, 6, 20, 0]
  - [87, 10, 3.0658105664965714, 2.9830764612264518, 0, 8700, 13, 6, 20, 0]
  - [88, 10, 3.4000730444004676, 3.1779311161640527, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 3.1585585777848264, 3.1543424108637654, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 3.2972589255756293, 3.168028121713055, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.9383451310342807, 3.386188880302102, 0, 9100, 11, 6, 20, 0]
  - [92, 10, 3.1142654762136606, 3.3165296851025143, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 3.326213789342845, 3.528898926203919, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 2.881453936469924, 3.406122390858555, 0, 9400, 15, 6, 20, 0]
  - [95, 10, 3.299596917158377, 2.9428258198283435, 0, 9514, 11, 6, 20, 0]
  - [96, 10, 3.0003889549356306, 3.195878308059573, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 3.5464059729276665, 3.429965178316256, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 2.832390926545015, 3.2292199324495208, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 3.08501248311712, 3.3288518968537772, 0, 9900, 9, 6, 20, 0]
# checksum fnv1a64 a4ad0654ed54b0d2
