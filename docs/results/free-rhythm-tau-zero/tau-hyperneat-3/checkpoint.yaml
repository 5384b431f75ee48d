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

rng: 16945712738947412342 12596079332877046661 8485806885750575638 990986890093918934 6114233429568111897 5949252715956186649 9029062464131852059 6524762364117968889 15952301974831240776 1837046515619802037 1928073788120304500 7826369657724683712 375119575486974487 9254237863197310764 7627233922064801623 11578393620514143132 16051196217543419759 16832287461112158287 11595593890807393753 6466885312940078295 7499541192983303285 17958759478900930473 7891524405114843433 5741513316381735961 122658414301954600 708367201007329591 16241014108126436632 290960540683023695 17215071446776036504 17923086446533711590 14575297055264274501 2076342149018013788 5783640194869583777 4890363128382314550 15367475304453657480 17854550507386526555 11506888752183573218 11175306561011389062 4232569865296901720 10504371682628967191 1143289335050466278 18198034080065130135 14604350502896631219 12010050594965876273 18215878758132602260 7428662486438355699 4843478250581520715 17888182309894998560 15430962847417834941 6109325692718368204 11863196958162243905 10571166895216748946 9371451721458375194 17779427487062582675 8931524031020105602 12500644311678760667 970486505094677438 5847255169197563834 6107087156593334259 17900803415402331276 4921368205959017230 16326047255946479228 9832780811446649909 17014723169292707372 13268441663636746893 3603752068352606157 12417539158097254906 12954824351056290509 1129322573049490434 13719953459801445572 11382980331914068980 8649313818872788311 17978064057837888440 2626275788233309420 6784371992343530352 4634762454891825782 8251600249320580737 12185741109550084543 11776037693746267379 16918749481429732547 8764655790596520069 18389626786789854254 7871060650729050654 12227718221352734160 251676787791929280 18203594680911776693 18413332471486063051 2270144059180163735 905934356530607322 6460191166672286178 14068083991802071221 841708129613501738 9567086545198768374 2000113887309596514 17331919052909502841 13468118659437655130 8099069601892561877 18218776414248330452 2816563770938233705 6973449220295840478 14249825943516080095 11029967918477931807 10304194483092049261 9014682213306450057 15390236854230959625 10587021369130018268 10833539547512109732 13901277535415274001 7748115763751888887 18121941702875383780 12212235341431940370 940137088297384526 14603454140711045884 7647926845589059543 13523491552992738741 5494997035292911364 14282124778272174709 16833412044724714769 81548347473659595 5385285737528583071 18143515887155484243 461764520993985139 10435868318887697310 8389532243289168673 12373931750064921755 5071385098321147455 2173644625764835962 13453047700182877236 1641224587103513418 5127919504480121366 9648138327371937610 6260177734454987484 3480878311035290894 14935823011241694625 15646520719048271685 2549150440598238473 5883473736651217565 11707130650824781447 11904773693956987793 9470714109556079065 4534912528881146219 14472411474970898629 11949437475336794612 16402208260050049252 3427325565725653258 12362351401777262040 5383633235630710677 3864415192172910233 1122358476582661028 8499924913904100641 1799302400347459382 13522823532996543982 5014167241300181352 6155962211447239652 15529301953395050095 9822040657226101223 7370419920642090726 10133889316513369542 14542021545816960769 12460913739859362315 10987253985479351828 8315082363696348652 506434382233550867 15652622128181570978 7691048896589405145 8461520320085676564 17470485129292660123 7295623732022467552 12520136515800427513 11410987726761093291 10426519656359339772 12594552069290928333 2734712773787982013 7152946128362700456 5310603168110044515 16493892161758309840 5060951947791629611 7938824288738131242 6296247367277875471 5211740833866120981 9349941768053497292 9614713172365077817 7207355784983204513 12624930141499937112 302346316983082259 7815838132893718931 9961477666490569916 724944113784943460 18093767653346748259 14833050233889347258 565863501611134047 11070565451420955754 4310324205058358600 17904216444965647241 9609376720763546292 10446605365211995284 17382439092362812320 2087454325740669528 15362350563245957075 4492399858045175262 6766043663335489054 14604429233619311005 15888255558043234722 9450433963887891079 11414989981770497961 10809162321614970400 14164569345676857236 16881104452943673489 14436964265030608797 15133482671500234219 15364506191152197411 2979737943299438565 17377023389530446227 2293907995124750247 11983058356531559563 1783666782260002551 5110782261968943239 4255027819187369965 685679473980389513 5093135132848100192 9642068350815837679 91870260106068603 13602396084505794701 15734475317191136861 4627974814730144706 12534358156991166029 16888620538758128565 15776749030409545377 17275375712762108703 4267601058938880853 11821800732236292578 8666903224574566430 17235226601634037876 17403322765159409241 769294313367570605 17522169861672704539 7348064689462110839 15293427525164518677 18248700207628400306 2832354381770058532 4314488765603567593 14936088158291283272 9073488011758789857 16785093989612831056 2845025950759268223 2971448228146241268 5055344138897228938 2930603315017623096 13572721632151940212 14127826024016863085 6932870501735062989 11175069271534687893 475459676859626783 9853027527767617404 2913377901078733908 13536216413202778004 13697320838292581979 6835808011139626978 11340571359340879243 14529542268406100702 16040289593451618426 1019387184732714035 5046425844260579602 13862417334337923519 9977310038319854915 3071397591852864629 8319850911598796008 18278627410910244907 4321509772716855829 930909484110273596 1960113269754182821 13323106677281750428 4575317597200766322 5364202948079314578 16094426444272398921 16077360478132129725 3855563221521844488 7159137074660027447 11056601905698742313 6076272347996340183 4278675234081820338 13434433182531725633 15154774259501097439 15852114443537114293 846377621584156644 6196213628345882133 4498286443928531883 16966271958242766283 2556502372316007301 1827303002368175301 16008835083415774637 1943255129419785936 6659776667228578220 10841839909902526949 5901374781087191010 5700404910876622377 12571454210096952442 17585549005037322303 16409987349769021847 11015902154182055634 15700216042499343706 7080251084769943857 9989371100845582635 3375443117527336443 13514833744779529789 17952610801968446973 1251701740953551255 7172581993330221483 9571955873826614547 5876249570717311644 12311335269714578702 10630413825830365532 116
next_genome_id: 10100
next_species_id: 156
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 7, 23], [11, 8, 25]]
  splits: [[0, 5, 9], [0, 7, 10], [1, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6412134624706696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.264319620476012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.021172039956646155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14602388394220905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7039382029767928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39500050319938707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07684656477289897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3364472706409014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8247278973308774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.074712897464217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09211709752105679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -0.5136541848593819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8584231188555673, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44673021233190835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5714796528847572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14276837130968864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4442636358975825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6076458719777083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39500050319938707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09191376900762072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8247278973308774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.074712897464217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8183747544620296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5950408040653286, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -0.5136541848593819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8268548265527178, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6057078873575463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5714796528847572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.056328275616954804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4442636358975825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9003820733595097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8074690451170468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09191376900762072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1201004444438194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20550123753809968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2493255209239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7799651164618968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7348820773312905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: 0.2715073721549798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.052762722659106, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6252907770573696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14494003811424055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4305324950219296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.264319620476012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4493173211758046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14602388394220905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7039382029767928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5327328708282667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7013456501829561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.061017368042376674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7414790824806334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7799651164618968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4728077680971239, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1795877757425406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7802186599577436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0177115903226157, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0021173933889711005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2762076328413363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.694983550730874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.056328275616954804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49786726088725314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7039382029767928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43430315100443556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7013456501829561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8288680740727754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2493255209239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3624813457518905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07220671663579892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1390007034910632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1720069414927008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -0.40608884451737415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11306879439655348, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6412134624706696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.264319620476012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.021172039956646155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44148850924990657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2628901419773173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33460408311938483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07684656477289897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9503360498396058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5281284871452707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7414790824806334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.023210630180840797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7799651164618968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09211709752105679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -1.1795877757425406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46811211801578256, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6412134624706696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4075918621165002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.021172039956646155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14602388394220905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7039382029767928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39500050319938707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7013456501829561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7414790824806334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8021824940080668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7799651164618968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09211709752105679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -0.5136541848593819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8121799770791241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8584231188555673, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6057078873575463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5714796528847572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.056328275616954804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4442636358975825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8566833647440688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8074690451170468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09191376900762072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.483009386221103, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7799651164618968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8183747544620296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -1.1795877757425406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8268548265527178, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16687708736276774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6057078873575463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3119230722355084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.056511446855748625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0730862248092099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39752247579442174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3755254859152253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09191376900762072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2493255209239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6449697523492006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7799651164618968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07606891314646136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5077756204228812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -0.3438098771567232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.27154085913836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5620487892737545, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.902658552058624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0834277606055065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9069321289945595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.264319620476012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4595752017944163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.495732146625088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.081015620704662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39500050319938707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07684656477289897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3364472706409014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7414790824806334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2465839919267914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09211709752105679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.380440613312006, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -1.1795877757425406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.529858725841496, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19555450875044633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7684551608049305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5966604030595537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.264319620476012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.056328275616954804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6515168632597826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6248889625837666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8074690451170468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09191376900762072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.730072011259052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4243504896182507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8247278973308774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.75809682587333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.074712897464217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16787151084609336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5136541848593819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8268548265527178, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6057078873575463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28278474391888864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5714796528847572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.056328275616954804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4442636358975825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7039382029767928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39500050319938707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4976974184403222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3364472706409014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2493255209239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.074712897464217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09211709752105679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
      - {innovation: 17, source: 2, target: 8, weight: -1.1795877757425406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7433751611551918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8584231188555673, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38603416960845105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.546852665789437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8639146643689997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06734893202711123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28656043388201446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5852794016318106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36185149573467873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09191376900762072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7414790824806334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7799651164618968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1285160503282739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2778658798991009, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.380440613312006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1795877757425406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46811211801578256, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.069337299840509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1677373250571075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4562117882780299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.794346270888111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.130591332366616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3125677634127932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9356287564064896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4821864831711467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.26419596016540137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5998982730222981, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1235860010948944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.979117307258028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.528321273218369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9356287564064896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4057395504349453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7062374109855203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.021665602818132346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1520461706991831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3422644691802972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.794346270888111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.267250597250471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3125677634127932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.397060265038817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.266995930315606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5625531476765073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8680378995630857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9340173071163023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1184354448957436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3931262920565093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6415263516649852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.420438796653349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5301195314914493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8722754242384683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.888626758613082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9014908373295863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08352902694513786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1677373250571075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.590778036515311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3422644691802972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.794346270888111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.114649701605491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.372557887601947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3125677634127932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9356287564064896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32877359158433306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5625531476765073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6869599470776615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9052804992665366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7316127794625285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.26419596016540137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9566426593704684, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32661783724830895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.794346270888111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.660467515315065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3125677634127932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9356287564064896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7540575903544675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6869599470776615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4020738810756492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7316127794625285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0595125414168627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6998467570625497, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23169035084400003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.069337299840509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03929499129785774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07809674422289614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1406778244547655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1677373250571075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.012289914132603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.069337299840509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9140208587457449, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47709844862933193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.651850938538402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1677373250571075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0217387849701365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6598033599614204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7267968551995863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.794346270888111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.407155634380344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.708895711211493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3125677634127932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3051200416999647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6869599470776615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06108106286686832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8804874099894884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5945117694949216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5297513992194582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6998467570625497, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3422644691802972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0216872235196623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3125677634127932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.374398707674357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5058542637395433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6869599470776615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7316127794625285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44616185627760474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6998467570625497, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12257715217178572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16942228124047362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.794346270888111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.069337299840509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3125677634127932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0614964502902673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5625531476765073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6869599470776615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8804874099894884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7316127794625285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9595878189291589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8167040750015453, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3422644691802972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.114649701605491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.749196921566098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.463438100775443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1385960756598461, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7316127794625285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1488727149428966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4838362757615877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6998467570625497, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0298664290159885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0191267590703985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.014895191141647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295072269697396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6486383352028696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.9153162415295215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.077144243541491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9377734795342807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7546274035620721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884972329317742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6531432176462681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3078857228213354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6924737177900733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09433019505780338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4179578938434967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22644410068971613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19092553342026714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6444205139863715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.966746770161602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3668341894305329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4577492830288288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.644196934158355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45619726026803253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7546274035620721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884972329317742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6531432176462681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3078857228213354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6924737177900733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09433019505780338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44248215735293667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.579615953482016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22644410068971613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19092553342026714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6444205139863715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.061656118519715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8502060860876932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3789560651706774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.644196934158355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2030849409755104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3650329461459174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.513029989531066, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6110113588045523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884972329317742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6531432176462681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3078857228213354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.356678053924012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09433019505780338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8197139745517947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4179578938434967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31355479115740714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19092553342026714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48754732207254964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3643238221070853, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.966746770161602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2776262036295312, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3668341894305329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3789560651706774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.62850046300857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.052462635360802645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4562993843333291, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6110113588045523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884972329317742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04955810679518613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0531978997969158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.356678053924012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3826193041899932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8491279474042175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3709030431038478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19092553342026714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34026250167332467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13515080125131368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.966746770161602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.172920860508488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3668341894305329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3789560651706774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8525663111684778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45619726026803253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6594951336408832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4743842347314264, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5117992312890491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29646397891725523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49806391626188695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3078857228213354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.356678053924012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3826193041899932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.091656671122115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8491279474042175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22644410068971613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2050431547512148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48754732207254964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6601288234502214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.061656118519715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.883056430959693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3668341894305329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3789560651706774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8408660442185669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2030849409755104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8791525131330644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2102658541197915, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7546274035620721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884972329317742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6531432176462681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3078857228213354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6924737177900733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09433019505780338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4179578938434967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22644410068971613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19092553342026714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6444205139863715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.966746770161602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3668341894305329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4577492830288288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.644196934158355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45619726026803253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7270681283039557, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7885644589801244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7837649439957006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7387393899055217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.270909705193059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23468527223675406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4603547714116405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6098297408283251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1403505111263823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3807463896709586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0691209391963585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8737005953089031, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41332651455401737, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5894431611462667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7885644589801244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6995492410383675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4121533627944616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.844509025657369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2622946445956207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48162033455435016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7885644589801244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1850190582816074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0691209391963585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4901155648601906, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.589880770927072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3652496643722829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9361916643172464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7978597538850364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.98316375236941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1764931719912248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6230905754931308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3573401294052454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7009462832208357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9500948053401708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.577309721657454, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0691209391963585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24852058591557502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9949152875474705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9484815931858372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3731333684728565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9032118221729691, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7885644589801244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8098908990921003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6682384958274152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8237099542744788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9215439135799226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.766342696045978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7111465332461075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8187654875903958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5480513549704862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48162033455435016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06389858737704213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3807463896709586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8020084080862044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4901155648601906, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7530668083546342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3701970861841306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28677693878600224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.189664962357098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7885644589801244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0577871619236687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2227260054013818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6635590271160752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.766342696045978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8187654875903958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48162033455435016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1403505111263823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3807463896709586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0691209391963585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6524806530338518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6499561902794713, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7076377667185056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.766342696045978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3078321948630057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12762460035319734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48162033455435016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3505811018815104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0517254920683818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.246053773485811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6647385850556635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.766342696045978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9196159281774359, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4139993329624543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48162033455435016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1403505111263823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0691209391963585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5456312259091578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24081862858162695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6126318555701686, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09625169881062279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.2462386740527585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8380276073747908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9708740056390983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5838876857671124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1403505111263823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4570480943352009, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7129804779547135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5948565943140799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04649665659753377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7311739645504334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7989827914790306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.048405299462785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0862915263371538, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17013763912567914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7511779027863856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5105292601992725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5245083993265895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4739907043564784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8187654875903958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48162033455435016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1403505111263823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3807463896709586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0691209391963585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7394143963009528, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.012687982886443017, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.806504598251301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7658842708708978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8187654875903958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.657362088749162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1403505111263823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3807463896709586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4901155648601906, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924341375259098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9072083488573266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8695085889554218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6396480392228192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6722973354869322, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.559424173572335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6932656391585836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.766342696045978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.327766763129952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4857228403098794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1403505111263823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48387215431657626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.059961362711543176, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.068262055413736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9712664531995816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6560861199373957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195718339173939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8040848395898255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9741178850772206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9529940608866159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.358425448517132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12368548364411998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41300620743319927, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.615539463393961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7204021211415392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7908168116652787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1935614466889718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2999342688932624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6448009726290648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.493740327890799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5066723374492665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8803635916071055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7885644589801244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9079364103738505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473971672321012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4279717971568298, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6075921906701616, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.599139939328074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5432073629257552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.577813701735738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.435120014567771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8500099732386692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1316265370181542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2748296355676363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5293344165997145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.236762249243031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8006188795390404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5514825996582814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6215320334197072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12637393550012835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8960305132742066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446710002424864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.257979410897717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6771981477079885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.595658261611059, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.599139939328074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5432073629257552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1913078963256183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23043155973075335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.212181275091459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2938739331297104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4766744841617331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7020908342781462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.236762249243031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4097475283508989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14031158011318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6215320334197072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6332070659628071, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8960305132742066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446710002424864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5549973346421653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0908038547125627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31774608111413577, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8962426817804043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2994390059168743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.577813701735738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.048450168053992215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.942413031772703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44511953683553473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2544057730592053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.932726630793952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9211128697437467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.035974919180030485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5514825996582814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5109219651395811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6693259387414129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4112160883288417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8443058546428384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5549973346421653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0908038547125627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11866918215061917, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8962426817804043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5432073629257552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.053862874942326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23043155973075335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8500099732386692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6911297644057566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2544057730592053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5293344165997145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43705226558595334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9062431837983675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49956015182637853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5514825996582814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6215320334197072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.368632094186365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4112160883288417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0431876479467044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9116414688661267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6702819756046867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.595658261611059, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8962426817804043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5432073629257552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.577813701735738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23043155973075335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.942413031772703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44511953683553473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2544057730592053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.932726630793952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9211128697437467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.035974919180030485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5514825996582814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4410863221745853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3051860120162091, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4112160883288417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1446668435403913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4923710827850074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0908038547125627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31774608111413577, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3743128430363953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6334669728107813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.577813701735738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9858056041851453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.942413031772703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44511953683553473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2544057730592053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.932726630793952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1061081004551783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7375697584574099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9876957959902716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.398210262310558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3333096329147883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3416523708026099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0431876479467044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5549973346421653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0908038547125627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31774608111413577, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.599139939328074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5432073629257552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.577813701735738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.435120014567771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8500099732386692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1316265370181542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2748296355676363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5293344165997145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.236762249243031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4398112954958686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18246759481997443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6215320334197072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5659286938264212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3750449103377191, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8960305132742066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446710002424864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.257979410897717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6771981477079885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.798420533109386, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.599139939328074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3769801285926946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6726487322094262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23043155973075335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2142066770485145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4686873732823906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.767171432596157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.932726630793952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0535397764482792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8006188795390404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9690688879953882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5514825996582814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6215320334197072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23953919419563918, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6130252662691819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446710002424864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.257979410897717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6771981477079885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.595658261611059, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8962426817804043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5432073629257552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.577813701735738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23043155973075335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.942413031772703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38966148912012716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2544057730592053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6258848417755336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9211128697437467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.035974919180030485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5514825996582814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6215320334197072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8256809439296853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4536040293038077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4112160883288417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0431876479467044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5549973346421653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0908038547125627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19704374771530958, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0216794028514657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3663015834877624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8631344899969409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.628004279310183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3298201068278388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42211152469598545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5081296529814161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.024940582938135142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6594184521543626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7053140137319784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01890921601154473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5988999428642159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.036957554406856066, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0216794028514657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9276320611200917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6062123329935794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8631344899969409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.628004279310183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9950101232015829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3298201068278388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42211152469598545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5081296529814161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46570799259273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6594184521543626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7053140137319784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01890921601154473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2963237795691107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.036957554406856066, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0216794028514657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2623209336349769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40327416383009473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.142339058936263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08724058879635666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19669345955469664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3327281375471708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5081296529814161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.024940582938135142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6594184521543626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5450334655562985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01890921601154473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.406706898406653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.634778102145037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01696363704233353, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4712463328102547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3663015834877624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8631344899969409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.396370054165253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1362463235357067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19669345955469664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42211152469598545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.024947374577644732, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05273163608662586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6594184521543626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7053140137319784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.306320526670003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01890921601154473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3406010730724394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40999155134817244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03240405592646513, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9737905470632888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.628004279310183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3298201068278388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42211152469598545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5081296529814161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9723553085635213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8883461046287245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.547533266434844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19600198327645646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4265694468400485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5988999428642159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4530956610261261, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.104909379670871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3538078780625996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.135819868200594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42268734188013013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7461589010889376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.583041888175283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7006109716653175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.457211222360446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5755257541668585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.243268360550548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8645579508760224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7556944313561667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5886225514925916, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0216794028514657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3663015834877624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8631344899969409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.361402535480711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8498551889954151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5278775004530011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42211152469598545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.729926220009369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.024940582938135142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6594184521543626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7053140137319784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2019798044448615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3092726359599691, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9531211566397264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9085893467589983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03240405592646513, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06877343329139218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7791378583792736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.540432248991149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18800778855632608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5548415949755633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3884979050186622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.541646221313537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5863285430030143, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4850165684132968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5806591835839501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4360655732782606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44234959023961395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9458274654328421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1362463235357067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.583041888175283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.729926220009369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.024940582938135142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6594184521543626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9823949232026781, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4931060293115803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7556944313561667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6905342835610666, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9970667395830154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12692446926744905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575408066652716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32570313559207476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5110799125370229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18827402703222815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5521145482576992, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.510704560770181, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5863285430030143, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.116429930295271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1589272156277317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.583041888175283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.540432248991149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0990087899755316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12168210409407136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.059476039635160294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.012658782391623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3281753171580917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1908290719291429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.783423147099002, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9970667395830154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8999953122999227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1519964085260515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575408066652716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.010522449588127647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02651663506076052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.540432248991149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08228219985854864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.649678837750449, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06320663241902347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7556944313561667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5863285430030143, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7884219788973352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.687345457842766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3248146875231965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1589272156277317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.006298104053773068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13106452345994596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4310456167497632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12168210409407136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9821511742283887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6845127386891241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9585485574591005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4526590003645867, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7884219788973352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3248146875231965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2809869276886365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2445738749245314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3919469008893367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1089246080242028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12168210409407136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7692006071881534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7978364965923463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.18377426246831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7178713065868203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.685584064918965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.783423147099002, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12692446926744905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8435860165833566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6098595645834349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.540432248991149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18827402703222815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4019678828234907, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06320663241902347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5893266834567166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.076933077496072, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9783998168166145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2266293638602892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15778894827693585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3878961528596783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4484058486612885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32570313559207476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5110799125370229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07229171993773154, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3905169658870376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.048498492355129263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6296081507078286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1908290719291429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.783423147099002, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9970667395830154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1406229418099976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575408066652716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007405082814641528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32570313559207476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5110799125370229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18827402703222815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8141104380803199, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6885612226565778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5822888765435642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7275802573009805, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9970667395830154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1805054400094925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12692446926744905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5018554923458405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12575408066652716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32570313559207476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5743620541486677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18827402703222815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.105018671823046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1131162441206177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06413678155597718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9524626147001112, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7884219788973352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8994629731737318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0584302068303764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7510290895916385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1589272156277317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836563907366252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.583041888175283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1089246080242028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7051250705981627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9460200428850216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7727069192567284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7556944313561667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4229386714084993, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9970667395830154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.048392392517518326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.302201774557917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4550894155764671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.583041888175283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.540432248991149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0835674628551677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.244384462102802, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5521145482576992, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06320663241902347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7556944313561667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.076933077496072, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5429227418391376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8704995720905123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6976673627100592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.302201774557917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08693988868213154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0646527869027886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08228219985854864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6932125936861032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6712381461375732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9958214551204048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06320663241902347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7556944313561667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2700478437891611, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7698800826201726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4229602624275595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6347590937884702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7542738591592038, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.370685285306965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0919945371038537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.454494877731833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24508048124703602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4480381991127123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.808762980804281, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3155981935692347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.019016829234338006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08983413390153605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2193649199759982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1240735457896383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43389399995383665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8667803609180103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48399577034847163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0346208939393287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.073949434378438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1674467788495383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1585287173975036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14636646692340083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.572970911761841, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0402597142565815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3296686092487713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.903704853326748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5097542864331519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25150991658443433, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4756893368907245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7108690501608295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6912812223179586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0141843147758816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6840054007577017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34759946385433027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5188657399944262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.542756477940101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4367102830398855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6655401541881534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4193031021596962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8374402198755211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3587405258143792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5486232260414114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.79581507141181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596164961117574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0031275728905147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6800635789570006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11140451308396132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5104428688124247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2602798763054532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.043492132663352, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4738733011927547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6347339324534996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6152140587722363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12242460556020174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.806025833741694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4729758947729237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0216206163698234, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1410972825467538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.268196427252674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1819072194334426, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6752166644013555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1782209132723787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3979521152888577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08445499956312275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5989895916313894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1647148386011659, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.152797984409798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.091300901030135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6831932313615969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6378923867467876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22713885924980332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03355774502166953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1713648314465508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.022642430204985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0633159484329515, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.80353290930969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.931701695157749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4174268817808635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4815746615784917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0878132354409376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3433574816325562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3429520345499375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7646591273767085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9320730962794723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2350207138178853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.233263822152022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6419434683088657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9002977662476466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2530403962911951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8782479963909464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7759087678568686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3437530500597172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7615139949021039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1170646414377405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.053760601605787994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9911869998761738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.493390491365283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.59826902046969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.01282857222073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06101639231865885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.220196196548924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19516042085552732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.007168240142177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6337268216844564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.229691309956137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.98526435114159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3051464505054007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0610956101825004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6123940819853356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15208303019364117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6527644079133457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555111373639842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
species:
  - id: 39
    best_fitness: 8.3522098084171
    last_improved: 98
    created: 27
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9901
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.021892620461638382, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6412134624706696, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6894692740484487, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5714796528847572, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.056328275616954804, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4442636358975825, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6298937022277392, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.39500050319938707, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3031359694457566, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1255893331361544, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.10667702153820413, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.013364638873158, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.6056930411805928, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.15920013668693067, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2342474896402923, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4728077680971239, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2013060206469348, enabled: false}
        - {innovation: 17, source: 2, target: 8, weight: -1.1795877757425406, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0382910281555364, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8268548265527178, enabled: true}
  - id: 67
    best_fitness: 9.99830228536441
    last_improved: 97
    created: 47
    members: [10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10032, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9927
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3380982512280258, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9503268030947534, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.195709037996395, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.6499314890311116, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9356287564064896, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5625531476765073, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.12531170250188461, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8804874099894884, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2653106186341563, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.60627873704828, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2645836717332506, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
  - id: 129
    best_fitness: 3.497691001516458
    last_improved: 97
    created: 83
    members: [10029, 10031]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9697982207613941, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7884972329317742, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.49806391626188695, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3078857228213354, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7028850328643277, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3826193041899932, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.06993866493501666, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3611683416580953, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.22644410068971613, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3997378630606916, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.48754732207254964, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.061656118519715, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2776262036295312, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.11223851748069252, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.31079200909305577, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.62850046300857, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9491938157008251, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9332241040522282, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25465721808848296, enabled: true}
  - id: 132
    best_fitness: 7.493842854273096
    last_improved: 99
    created: 84
    members: [10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052]
    representative:
      id: 9942
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.15271428729938108, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6820832408428972, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.508569499805909, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1180101999488405, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.474076085606947, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0792386893543244, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.766342696045978, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07591235734534862, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8187654875903958, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.854060477073652, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7955387011097625, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8272262363988887, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.247803161370073, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7629289569687598, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.908246577806393, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7814666004435701, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.49575220001067744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.01711007898265615, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.09651773610662047, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3280244928481433, enabled: true}
  - id: 145
    best_fitness: 6.141600577962647
    last_improved: 94
    created: 91
    members: [10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.229303733507288, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3302755014701884, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.053550753074389584, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.435120014567771, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.8500099732386692, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.44511953683553473, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5783393967242889, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.932726630793952, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.236762249243031, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20680831786455575, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5224293204620392, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2899285623792836, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6215320334197072, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7763224220417578, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2208698246506059, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.6211203234999823, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1265786466462506, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.288480301443256, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5822731160450371, enabled: true}
  - id: 146
    best_fitness: 6.141600577962647
    last_improved: 97
    created: 92
    members: [10062, 10063, 10064, 10065, 10066, 10068, 10075, 10082]
    representative:
      id: 9973
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0216794028514657, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5559053987942075, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7032069356813019, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.20461607822506012, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.72102372710485, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9120029635633633, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.11389891796395121, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.42211152469598545, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7880554633820256, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4183101367783373, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6594184521543626, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7053140137319784, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6834036689159024, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.01890921601154473, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8679468330781841, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.036957554406856066, enabled: true}
  - id: 152
    best_fitness: 1.9421073971834724
    last_improved: 99
    created: 98
    members: [10067, 10069, 10070, 10071, 10072, 10073, 10074, 10076, 10077, 10078, 10079, 10080, 10081]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.7884219788973352, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.687345457842766, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3248146875231965, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8895315469422845, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1589272156277317, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.847135575008972, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6291161233011295, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2609182445857041, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.583041888175283, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1089246080242028, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3887976724996314, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.12168210409407136, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3336933553067719, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8228517315392125, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.9460200428850216, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.032814285338116, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3622360565636253, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5883266015468376, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7556944313561667, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4526590003645867, enabled: true}
  - id: 155
    best_fitness: 4.918118289151896e-13
    last_improved: 99
    created: 99
    members: [10030]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6720342545142595, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3112409365623932, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1713040917705526, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3826193041899932, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6783790208029533, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4179578938434967, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.22644410068971613, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.19092553342026714, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9986362124248174, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.03494151928851452, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.966746770161602, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3668341894305329, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.62850046300857, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3874899345333953, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.775174234307741, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
champion:
  fitness: 9.99830228536441
  generation: 97
  genome:
    id: 9714
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.069337299840509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1677373250571075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
history:
  - [0, 0.8900959477733, 0.028779898246553325, 0.13013728981119208, 0, 80, 2, 6, 20, 0]
  - [1, 0.8900959477733, 0.047808710162803775, 0.1629276460754743, 0, 100, 5, 6, 20, 0]
  - [2, 1.6898265817498626, 0.14244306324304426, 0.3009339139416516, 0, 235, 4, 6, 20, 0]
  - [3, 1.6898265817498626, 0.21111100698620328, 0.3363766806442115, 0, 300, 6, 6, 20, 0]
  - [4, 1.7600957749311092, 0.30340631380522376, 0.42029168481183143, 0, 414, 4, 6, 20, 0]
  - [5, 4.8906817378287, 0.511691381764096, 0.7518675551068572, 0, 593, 6, 6, 20, 0]
  - [6, 4.8906817378287, 0.36340411085758767, 0.8812689401699422, 0, 617, 7, 6, 20, 0]
  - [7, 4.8906817378287, 0.4073610896986731, 0.8806594414878371, 0, 713, 5, 6, 20, 0]
  - [8, 4.8906817378287, 0.46349336963804083, 0.8551954875795493, 0, 830, 6, 6, 20, 0]
  - [9, 4.8906817378287, 0.5276326739725652, 0.8481956790140968, 0, 920, 6, 6, 20, 0]
  - [10, 4.8906817378287, 0.5172624234571037, 0.8102532851461518, 0, 1011, 7, 6, 20, 0]
  - [11, 4.8906817378287, 0.5750283651378499, 0.8587817711014563, 0, 1112, 9, 6, 20.01, 0.01]
  - [12, 4.8906817378287, 0.6508013021542794, 0.8796991080973525, 0, 1211, 7, 6, 20.02, 0.03]
  - [13, 4.8906817378287, 0.6986054920764032, 0.9287661519242277, 0, 1314, 10, 6, 20, 0]
  - [14, 4.8906817378287, 0.6347958058837854, 0.8634153379397924, 0, 1429, 11, 6, 20, 0]
  - [15, 8.00993846580938, 0.7085667561613934, 1.2729512159451806, 0, 1563, 12, 6, 20, 0]
  - [16, 8.00993846580938, 0.7618378213443897, 1.2337455724489965, 0, 1635, 12, 6, 20, 0]
  - [17, 8.00993846580938, 0.7716833131490808, 1.22703520753068, 0, 1726, 9, 6, 20, 0]
  - [18, 8.00993846580938, 0.8268768295302169, 1.2458808290561294, 0, 1814, 8, 6, 20, 0]
  - [19, 8.00993846580938, 1.0065849132179463, 1.3242826222028647, 0, 1919, 8, 6, 20, 0]
  - [20, 8.00993846580938, 0.855731250485483, 1.2927285336190428, 0, 2018, 9, 6, 20, 0]
  - [21, 8.00993846580938, 0.7190011705790802, 1.2798000703323553, 0, 2113, 10, 6, 20, 0]
  - [22, 8.00993846580938, 0.7337264194332215, 1.2968498667092911, 0, 2214, 8, 6, 20, 0]
  - [23, 8.00993846580938, 0.7368343015010399, 1.2723893760294502, 0, 2315, 8, 6, 20, 0]
  - [24, 8.00993846580938, 0.7795298438204461, 1.3211582675250124, 0, 2417, 8, 6, 20.01, 0.01]
  - [25, 8.00993846580938, 0.8971030031766127, 1.3309288344624832, 0, 2514, 8, 6, 20, 0]
  - [26, 8.00993846580938, 0.8349403109302369, 1.3317073359120914, 0, 2613, 7, 6, 20, 0]
  - [27, 8.00993846580938, 0.9821435518194386, 1.316508123519538, 0, 2718, 8, 6, 20, 0]
  - [28, 8.00993846580938, 0.9462712052392769, 1.3204757374319593, 0, 2810, 7, 6, 20, 0]
  - [29, 8.00993846580938, 0.791314292206942, 1.313686950302317, 0, 2924, 7, 6, 20, 0]
  - [30, 8.00993846580938, 0.942725881847537, 1.332780269809313, 0, 3025, 8, 6, 20, 0]
  - [31, 8.00993846580938, 0.7765772856470676, 1.2322894992679763, 0, 3117, 8, 6, 20, 0]
  - [32, 8.00993846580938, 0.705145078295671, 1.2332779231234479, 0, 3220, 8, 6, 20, 0]
  - [33, 8.00993846580938, 0.5896575870423547, 1.0696166275386718, 0, 3300, 6, 6, 20, 0]
  - [34, 8.00993846580938, 0.6540369921761956, 1.0864615062688436, 0, 3400, 8, 6, 20, 0]
  - [35, 8.00993846580938, 0.8689436984249254, 1.1631329405608413, 0, 3500, 7, 6, 20, 0]
  - [36, 8.00993846580938, 0.684608543337765, 1.0507793028970165, 0, 3600, 9, 6, 20.01, 0.01]
  - [37, 8.00993846580938, 0.5679538318486685, 0.9962014354153972, 0, 3700, 11, 6, 20.02, 0.04]
  - [38, 8.00993846580938, 0.5678974892547837, 1.035519328460155, 0, 3844, 9, 6, 20, 0.03]
  - [39, 8.00993846580938, 0.5460650361108429, 0.9981120394937878, 0, 3971, 8, 6, 19.87, 0]
  - [40, 8.00993846580938, 0.536192450722593, 1.0136102870029862, 0, 4037, 5, 6, 19.89, 0]
  - [41, 8.00993846580938, 0.6150320562819884, 1.116341106657166, 0, 4142, 7, 6, 19.93, 0]
  - [42, 8.00993846580938, 0.6287455485282585, 1.1322622467482728, 0, 4234, 8, 6, 19.99, 0]
  - [43, 8.00993846580938, 0.6765826019039599, 1.234151888611875, 0, 4329, 5, 6, 19.96, 0]
  - [44, 8.00993846580938, 0.6019627093266737, 1.1166571495393571, 0, 4437, 8, 6, 19.89, 0]
  - [45, 8.00993846580938, 0.49397329305566856, 1.0739355282034937, 0, 4516, 8, 6, 19.9, 0]
  - [46, 8.00993846580938, 0.6376761192583567, 1.0861009535511381, 0, 4619, 9, 6, 19.86, 0]
  - [47, 9.87740949826954, 0.7616080753942137, 1.5963470821501944, 0, 4738, 9, 6, 19.81, 0]
  - [48, 8.112269525668243, 0.9489316769872401, 1.8419050180513916, 0, 4885, 9, 6, 19.97, 0]
  - [49, 8.112269525668243, 0.5627701630084259, 1.3069573205663017, 0, 4977, 7, 6, 19.86, 0]
  - [50, 8.112269525668243, 0.8021545890407005, 1.3674274562373043, 0, 5073, 8, 6, 19.9, 0]
  - [51, 8.112269525668243, 0.7350112486697491, 1.2587397040631263, 0, 5170, 8, 6, 19.92, 0]
  - [52, 8.112269525668243, 0.7784634736128672, 1.2027799386114393, 0, 5276, 7, 6, 19.94, 0]
  - [53, 8.112269525668243, 0.5528743362603445, 1.1689850650339355, 0, 5388, 7, 6, 19.92, 0]
  - [54, 8.112269525668243, 0.6473665299347954, 1.1909895574527884, 0, 5475, 10, 6, 19.94, 0]
  - [55, 8.684278018283917, 0.7417828867167635, 1.4631020642741415, 0, 5563, 14, 6, 19.88, 0]
  - [56, 8.684278018283917, 0.6823561876085752, 1.331165761108464, 0, 5636, 11, 6, 19.9, 0]
  - [57, 8.684278018283917, 0.6544360275506445, 1.3517894646895325, 0, 5738, 9, 6, 19.92, 0]
  - [58, 8.684278018283917, 0.7378503980232037, 1.2602566044262815, 0, 5859, 8, 6, 19.88, 0]
  - [59, 8.684278018283917, 0.5780071620026509, 1.190563872434071, 0, 5941, 9, 6, 19.9, 0]
  - [60, 8.684278018283917, 0.6231731906049482, 1.2428148859761752, 0, 6031, 9, 6, 19.9, 0]
  - [61, 8.684278018283917, 0.7485952565127967, 1.2575696979372781, 0, 6137, 10, 6, 19.88, 0]
  - [62, 8.684278018283917, 0.8031059459349774, 1.371803185239702, 0, 6224, 13, 6, 19.88, 0]
  - [63, 8.684278018283917, 0.6063984519361588, 1.1638290925579562, 0, 6331, 11, 6, 19.94, 0]
  - [64, 8.684278018283917, 0.6859005075027572, 1.2266614543795913, 0, 6451, 11, 6, 19.89, 0]
  - [65, 8.684278018283917, 0.5961943382040095, 1.2334284444291108, 0, 6527, 13, 6, 19.9, 0]
  - [66, 8.684278018283917, 0.858185803856361, 1.3591775798151196, 0, 6612, 12, 6, 19.92, 0]
  - [67, 8.684278018283917, 0.7918657083137789, 1.3106985426581985, 0, 6717, 14, 6, 19.94, 0]
  - [68, 8.684278018283917, 0.7422048013719155, 1.2821941647938164, 0, 6808, 10, 6, 19.93, 0]
  - [69, 8.684278018283917, 0.5575426064763311, 1.178084800475453, 0, 6911, 12, 6, 19.92, 0]
  - [70, 8.684278018283917, 0.8203099691927309, 1.3053586560345052, 0, 7003, 9, 6, 19.85, 0]
  - [71, 8.684278018283917, 0.6681185592326581, 1.2085691679849522, 0, 7117, 13, 6, 19.76, 0]
  - [72, 8.684278018283917, 0.8630372821072463, 1.347494977132317, 0, 7209, 13, 6, 19.9, 0]
  - [73, 8.684278018283917, 0.9013994046062382, 1.3975218066169535, 0, 7312, 12, 6, 19.89, 0]
  - [74, 8.684278018283917, 0.8734905219008285, 1.3709687595030213, 0, 7408, 12, 6, 19.92, 0]
  - [75, 8.684278018283917, 0.8078347088271687, 1.4232622361842397, 0, 7516, 11, 6, 19.79, 0]
  - [76, 9.738447210731623, 1.0097368039049834, 1.7242627321588446, 0, 7627, 9, 6, 19.87, 0]
  - [77, 9.738447210731623, 0.7535737150352994, 1.427764019144297, 0, 7716, 8, 6, 19.86, 0]
  - [78, 9.738447210731623, 0.7291163117509676, 1.431399889035499, 0, 7812, 8, 6, 19.9, 0]
  - [79, 9.738447210731623, 0.8245967110307916, 1.524293090047069, 0, 7917, 8, 6, 19.87, 0]
  - [80, 9.738447210731623, 0.7525722960729303, 1.5511443216596679, 0, 8016, 8, 6, 19.91, 0]
  - [81, 9.738447210731623, 0.8170272225133565, 1.6754395299389049, 0, 8120, 9, 6, 19.86, 0]
  - [82, 9.738447210731623, 0.741329140352793, 1.4752271863568773, 0, 8210, 9, 6, 19.93, 0]
  - [83, 9.738447210731623, 0.8211214147758754, 1.6449884489182476, 0, 8324, 10, 6, 19.82, 0]
  - [84, 9.738447210731623, 0.749581063254076, 1.440822125972305, 0, 8417, 8, 6, 19.88, 0]
  - [85, 9.738447210731623, 0.7090332538057237, 1.459366691313414, 0, 8513, 8, 6, 19.91, 0]
  - [86, 9.738447210731623, 0.7794435788993535, 1.467979296400338, 0, 8615, 7, 6, 19.89, 0]
  - [87, 9.738447210731623, 0.6645082846267207, 1.4542352530833853, 0, 8718, 10, 6, 19.9, 0]
  - [88, 9.738447210731623, 0.6783273915390651, 1.5094406349381209, 0, 8813, 11, 6, 19.9, 0]
  - [89, 9.738447210731623, 0.6902009675954954, 1.4172247108070077, 0, 8918, 11, 6, 19.86, 0]
  - [90, 9.738447210731623, 0.8170799819349337, 1.6344532721523917, 0, 9011, 8, 6, 19.89, 0]
  - [91, 9.738447210731623, 0.801407928238056, 1.4243257971292915, 0, 9114, 10, 6, 19.87, 0]
  - [92, 9.738447210731623, 0.8840141699915123, 1.7213154767647427, 0, 9212, 8, 6, 19.89, 0]
  - [93, 9.738447210731623, 0.8322896234706427, 1.470548759728869, 0, 9316, 9, 6, 19.9, 0]
  - [94, 9.738447210731623, 0.9702021535376782, 1.5735395066643296, 0, 9410, 11, 6, 19.92, 0]
  - [95, 9.738447210731623, 0.9274017765633218, 1.4575561629979463, 0, 9516, 10, 6, 19.71, 0]
  - [96, 9.738447210731623, 0.7988463088791721, 1.402012881887344, 0, 9610, 9, 6, 19.9, 0]
  - [97, 9.99830228536441, 0.9078061411734352, 1.7179117490923226, 0, 9714, 8, 6, 19.9, 0]
  - [98, 9.99830228536441, 1.146261910102543, 1.9482215587117369, 0, 9818, 9, 6, 19.86, 0]
  - [99, 9.99830228536441, 1.0495666207512853, 1.7449317868464478, 0, 9919, 10, 6, 19.86, 0]
# checksum 92029facb33beedb
