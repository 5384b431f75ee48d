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

rng: 3033929899903853706 111104169668224161 4672492944811363689 17789251744173826207 14879035291677949747 17949569342414452975 18028276885037183140 15466480487119788085 10973572509200999086 6935496834175201780 4595229332509101730 3752774549192164533 11681002515643774804 17560728016585413694 11301458158001339497 7665175278998424780 2084727763912684425 6742978909674203368 15214336932465971671 16625124149403233654 18179642456432425517 18239081022350581516 3283429310202914362 14334568225586455890 16162459677500752570 18336025169621924894 17355599200317366558 13646760463904664035 15971298255407508532 17752026001791838673 8445947587794719387 1620949618161039203 5315902936147972974 12577084868482721383 7716025811375801423 17616741964913819472 4262998123375585814 11092505959293828946 15323702131371940017 5389885137556780562 9213357633769120178 17856535313811527705 8018070783751253794 16597534653020871266 8390011213186266068 4306824313443071021 11887288589613158310 14421627993564271141 1994096033803603875 5135508786033181725 13628588260038437515 4335154940300066921 6321739181771056835 1734832174218759640 17688327648914974303 14273565687741784910 6699612626542588117 10528460501374398572 6201141202027179098 10355660421715412886 15482014164607768482 10190924816790255867 1942671684132561946 14272091637315442327 3044336647795915919 2901119617267223604 13264514330205068599 11114494425922986336 6118611924529664355 6571625623868015567 10884166616269715938 11277292068106542665 13756967172059065777 5366475283572341423 8386283858617793843 18032218897288116983 8624836343730748762 13434555458469372595 17090206275106539125 6227245991240132206 2325686988245985896 3112950899486539831 6832928318486555042 2774882934961707905 13411140227902681233 15274696116541289689 11583596458809796987 1612466048297913402 5407135219770480323 8892463218033101316 6349691437310379958 2106788531148616708 18119504231921987650 920323040325088000 2003482196328865972 17880420464461371098 11173442124961675229 7318847001833115763 7843088171509317384 4171099626462448047 146968941934951486 11090179494015446821 4451215677613239871 13180725954661101456 6041526240307403030 13551169438082298530 13300724516727589710 3828398345872387659 12466722192292012751 2782159291829545671 5578708403235810197 10008011807414081849 18197137864361257207 7311985750937210102 9431059395189207534 5733076577249710804 13863915236352059500 12653244881056758460 16576342616133301097 16307066504642434851 3165564397753121082 13825678167428909859 13867249536311864902 15985592861080689554 10107216380481202790 12745293406084388981 5777613992074162335 12856329376009235129 9108035373640924751 3690372265219072738 4098882635571685243 15407985528769521470 10574144463390895614 180591536757444494 10547600993108809856 7407884715384336460 15824310201872440962 946051083096057651 17187411760556598993 8802629743933514432 904197604968734323 9770129321545016922 6889716421004374830 12394801066628731310 12110005298698432729 7115071865632854952 13895543530015874554 14702550340852461662 10543844939617566168 15855398399764783608 16364431378092140857 4343959152979337025 8237309741006957480 12113079080536531505 9027552936116998093 12827966865065200903 18243225204445747242 2575600752784674356 8918116531811109155 10689751841015343963 1302449170850927114 9643064476189170244 16976769800302121875 14025847328318069365 15747318900672515486 16281246308714371909 6140121382505464983 3458374063163600943 709900831413714254 5711327376981607027 10697465051473496680 6238933753746016367 2096121598423414906 10442509068810966556 18324448594273379253 16273800659895961476 12316202078979767230 7686153673685030866 2243731384207749320 9965518636956885492 14387138637572261050 6337194969033064181 16502821966230265203 8573413559803997202 11258497161429773500 16327473735887792653 17514647639578330492 14029862712662921142 6149737287955904799 9113343490917076632 13085836564494312145 4949126669055932651 10633192774279880223 6119940274617300813 755385829131843371 10401341853154273027 4584078372793891582 5283659164235834205 3401953509338423505 18255831752040273989 5238945404733899518 4941704347406541848 4418721977073160094 3570691020290727710 18139486975706859599 9625949004384161318 12645031280694901432 18334001197240172760 8594277007460535228 4134019852404183988 17206775464043705543 15477613340630601657 14589487521511144405 1034299200112860045 14841189900482470684 13158124717216661521 1432964613764363756 7105212519930356061 5217275621186818513 10708975727694672234 1482982209537513412 5094958321270517403 14011599319548482003 16117308647849257356 12982907684464188576 501530816427959438 4044357612370743950 14820002147996392893 8652557872264711989 5204685513509585824 10837789469520590380 13413489628686451466 12984671625267313591 7433948796653636680 10499244088847252646 15813144811790365567 16933140876020910236 6483946802187594897 11426173369513104615 939623960503954950 513473945818605661 14980003401176419131 6202900548622317386 17068188767595052822 802421029044417877 9696244678981531793 8248811616890941297 6197587779445202262 4422377588601020267 15267582470951588688 8040792483667697148 1782236038388633837 5179559597431847824 17283838552604716846 16932528844335652316 7094380322987654162 16476853896578629572 6373585171428719452 3190845172378120067 17424794889329111762 909120731226791773 17418920815618173877 3094209269224532388 16728430043983458921 5892053247610084733 16841505824977847159 11157488908451923851 11380939159146455022 6056528810551139597 2513886485747441377 17305273683399020071 204051987754944726 5862007752136279428 16804361004933028110 14424731678912093445 10385541781190127856 2617251016734126279 11237388037445163039 6730210244861836517 11642770665005907489 4098699022155309183 12112125768911626473 5596145736041441030 1058823691482341041 861689373097860608 18179942150701641145 11366599313693293455 868771161086860180 15551846734706399075 17336968464870218157 13442989899690550816 18368546417296530809 4262164093078301652 17537033852808203771 9860078291014500432 14227138771621801237 12619491264634644992 524009380612859454 18176878423509438097 17877852691168776700 1877521898486651366 3233682891582344217 6283600775838801856 6881477455313196601 10806603943161357697 10124166205879206581 2147219329475553977 13177609343535573483 6202109779846184945 7884862369911952977 6424343496084509538 15037451267459456834 4
next_genome_id: 10100
next_species_id: 19
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [0, 11, 18], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19]]
  splits: [[0, 5, 11], [0, 6, 10], [2, 5, 8], [2, 6, 9], [4, 5, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3861413859447691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7533083924704056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524028256602951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.471923238258551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7949360735881714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14835096622532995, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.686912003672985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8505704663171902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005870446463143275, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2500094747623285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8583641711495797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.302934223237626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7525478253954091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.027826996216171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0646642761954817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27795060336890065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8181854353639966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7187680187579022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.654045621352247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2952991329133484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8233836298263792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14156356028919637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.3995829689404635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5518799235020888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5449071299355426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13782617464606872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6165517028843281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3256926723290827, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493172915083002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7504003656428084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.038189032995760375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19218493706422046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5415619329187944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.296175682220993, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.337298239715977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.389263488623846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2187687909786935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25743943953264836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5154766814404601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9315302987354636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.217057707300705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2509316225088476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5538053839042765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6750305013021917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7504003656428084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.472064948554429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19218493706422046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606074474012035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2192692918452317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493172915083002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7062114874674177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7442189927331483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9888946824009546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9464471708154011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.296175682220993, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3774562435540876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.016003489216727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8959057047338954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13782617464606872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3312691437711788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8685535107919744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9315279203329525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4108803206029454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.104956067781052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3772873770454313, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.529633243925168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9852127877645631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1530920985772966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9028999326636007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6139294893874836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7822657328548148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.349209528267815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.519070288387028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6223079603564345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.296175682220993, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8389900300707085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4130694462236767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4906431360074477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37788466148868927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8533182936368584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.76758703865382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4745111045547565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9315279203329525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3885138093871376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5088978969957276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.192673331401759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0631445756103015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9175817974692019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5198688008152534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203052712408998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9464471708154011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493172915083002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6848019216146102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.916751777445934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.009301987810447665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5829659102252767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4623604735828595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1887942129615943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7090568345434771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1763267830871977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8823001710221838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4440017724188339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.038182935425107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8441806904689986, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1419627526237273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.654045621352247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.59131684897579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5538053839042765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493172915083002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7822657328548148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.349209528267815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9478106473906508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6542904701369316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.296175682220993, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.078785432654426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12380861720208092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.220550623016715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9172796600223547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.368846452890947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5157774537046487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0643461390205244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.86153202859159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7524796071645539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31038943773018246, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9464471708154011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.972273186543131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3088830961364746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9315302987354636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5672475261450791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.872708215579963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7731699923806945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10347196523830582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6831258089221415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.654045621352247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8658581720786547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7731699923806945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8312982586704627, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.436641184895612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5420567984130205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5538053839042765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8385876623128135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1887942129615943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1763267830871977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3876243947128698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8441806904689986, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9709643309153274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3294301823787973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.275909244764693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5964470881633976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.027826996216171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3834977504578294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8486508664490973, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7491349133855474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4350180055225358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3363262930337196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3781056376220726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.444680749497902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4641425878786874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7731699923806945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9213616503981137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8974530608684868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6750305013021917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0542125062376693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.472064948554429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0233051899534544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3861413859447691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9767005344177173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.999930039721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3327627118354293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.471923238258551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2352125084088739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3193623193071799, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45739801856945483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5268793991373997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.118057436901185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8486508664490973, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8690474750049186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9335214468911661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.795262925843837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45812995302894555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4906431360074477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.513573817244552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7565384488870865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37788466148868927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0675170114637824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8404667553953864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13422356862221324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5999052149308937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3597726267735293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.745104557294886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.045131537435644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9665933608258666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7822657328548148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.349209528267815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6938198941850233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.368846452890947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5157774537046487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606074474012035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0317293829828644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04639484522632409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.999930039721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3396647507672605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5732292759454254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.793068588623252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2900519601540272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6142407224552899, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4687758012733392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524028256602951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4308397097036667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4440017724188339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3834977504578294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8441806904689986, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.482014000048379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493172915083002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9506725953812177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5506299113733895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.519070288387028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12808644719661955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.296175682220993, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.005221812642694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3861413859447691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7212595396254673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13782617464606872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1026148429394955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4623604735828595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4926725073703446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1763267830871977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.540998097051176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8441806904689986, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35735849760490757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.999930039721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06269430813888532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5829979300830552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9315302987354636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.654045621352247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11421180460684105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22558662360550186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5360973314281932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6158895635691425, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1017083436285424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9315302987354636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.004522078798061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8233836298263792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1278382023949846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9158089542268977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5244703009684075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.104956067781052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1278382023949846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6058742799959196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.999930039721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9989664935360556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03333490635113412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5643070370341652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0489332412918406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.804719069434218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19126686216816902, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.043064766159316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6141984351341732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37788466148868927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1209633078242012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5548440965758652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13422356862221324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.314215017911242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5776439225090886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7268046164925184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.028139121260118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13782617464606872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7458824191784248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1409731523365187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8136304868836657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5538053839042765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0039806104951094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.511879446322278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8388028539046848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.321859422789006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.654045621352247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7078924273186311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5538053839042765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4113786428729811, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8076864567258732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9688811225052704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.647049790905593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.701589523238189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6573731062689665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860189344708924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024100574739810532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.28846594149349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11421180460684105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5237423493081115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.038786346932752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3024965334685548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.86153202859159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1278382023949846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.104956067781052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.481194435945215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.147045181680329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4402363296245009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1621015596596513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.999930039721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1174644420570109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21180387394545652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8076864567258732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9688811225052704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1763267830871977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.213974173639333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4706094436761385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.388468402357239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8441806904689986, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.078785432654426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6668096372896066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7671928492963287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.37793340433463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.768010249760973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6236456202690346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8424246650808018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.86153202859159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25639014623811685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9830707354988357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6670684841075167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7030370153011514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.1500567454610735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06512966047552238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7533083924704056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4495935976586136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6055501049549712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.471923238258551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7949360735881714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3193623193071799, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3256046199148512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9853570950182569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.67759236182487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2360451577153242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9172796600223547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4267461159032315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.86153202859159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1887942129615943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.46748509080108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.485619735651214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.939345479906233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.917073275488215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.511895790052275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9315279203329525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1278382023949846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.104956067781052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.165326208106987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0838038620976844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.471923238258551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954454518586537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4432771647845923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.674946474221955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05724097677190859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7917453975139237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4906431360074477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13422356862221324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7470888585965301, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7499138602594266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5657673426628396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.519070288387028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40558667380660973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2464362585959288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.219437472285448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9464471708154011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2566694196410328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6976966224120904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5562987152984005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732685277423247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0187097328731736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42745033691497913, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3861413859447691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.647049790905593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4224959922167548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5772471531083905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4529523895096268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8952453204444022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.029621523198714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9315302987354636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.654045621352247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1361206258031964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11421180460684105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.242046574131498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5360973314281932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3748568505547345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9315302987354636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5664392594329617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27979038597172956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8233836298263792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5538053839042765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3825987738376856, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.483051185041452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5470339300188611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6524997289808736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7757887761962237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7876151250514378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9144589776387599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517573561439685, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4623604735828595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1661515825027089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.951494790825894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6498068039342844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.76236813645785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5849898009193906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1766942518443667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6295323308322491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.580059873570514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1563491564885373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7533083924704056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0726096100615046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5689685308163295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5104111491671197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5672014305934383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5856421386086439, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.905700548021219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5255583673936617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.7458053520237895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6597159963851675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7837425833968001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6057091703370485, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7547030581712946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0254587862931692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24132763313582006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0518113727331975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3861413859447691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5451297193884974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5937436259429514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.435647362493715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5157774537046487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2935977887457863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6873163312058711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3193623193071799, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8385876623128135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5769697291207945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35857658366510314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0640127078172714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.410986481877872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7731699923806945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5069174735955444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7131883099151985, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.831082788256419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7504003656428084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6615876444610604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.472064948554429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4906431360074477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9315279203329525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1278382023949846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.752353347483128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.104956067781052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5556516979197106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9311873160713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9605950023567253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.185409792882147, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8385876623128135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37788466148868927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175209454021786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18842816216290892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1257484701253821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.076753797436555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1509923142211259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7540198679763517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.999930039721192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4913232981541111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13422356862221324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.483755053597975, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4611547069377204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.141233882496873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5680002562179434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.1445934770203205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31407726212917453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.027826996216171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3834977504578294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8486508664490973, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.615345620306014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4693318811175096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.368846452890947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5157774537046487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7339323834107205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8717037850878154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5142594137957873, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.01211044642365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5518799235020888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.198578066562643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5283225076109919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.643250555006833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3614563163548076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4628636421471797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6772585971048324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5615408992147071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05417920618928285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8145499108305523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.537701702394541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7343268198568071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9464471708154011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3682118121655509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8741210197399587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7121028497122739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7533083924704056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.564623020459357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.472064948554429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4443837426000857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2813717415230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7949360735881714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3193623193071799, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5639198370326324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0039806104951094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.590472239903045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524028256602951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9113814772275175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.519070288387028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8305817271589645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5419989404630453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14835096622532995, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7533083924704056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0189417016039441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.806420584770565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.524974088685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.57678543911814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6862623582709367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7949360735881714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6331867946256384, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.005221812642694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7882163524830923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8237417625951642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.215792145650285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2717948174926064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8179402241469886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13782617464606872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1881084017536683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7242366190075192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7175283510937235, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.573773091344718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.563032900219426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5451297193884974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9414401277053748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9172796600223547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.368846452890947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0562782755353952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.471923238258551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606074474012035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9264968934306306, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 17
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9901
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.769967496816289, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9958234945077544, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.782242494865092, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0682466988512449, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5952929205547517, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.94364245269969, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.713076261319546, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0394143971686085, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7640886466821142, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5311348256929431, enabled: true}
champion:
  fitness: 10
  generation: 17
  genome:
    id: 1742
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
      - {innovation: 0, source: 0, target: 5, weight: -0.20101265313598116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1902487096413263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7528617950201233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7246694395234736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2982778474804557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.512473807082782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4835912610625317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47826289564312674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06120984336425955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13342744785252858, enabled: true}
history:
  - [0, 0.002892196321344399, 4.1342005596997805e-05, 0.00031203297817077887, 0, 73, 1, 6, 10, 0]
  - [1, 2.396931331794527, 0.024020829117296225, 0.23848670204593417, 0, 186, 1, 6, 10, 0]
  - [2, 2.396931331794527, 0.03626112370288916, 0.2530267381841672, 0, 200, 1, 6, 10, 0]
  - [3, 2.396931331794527, 0.025986183032298334, 0.23911200742848282, 0, 300, 1, 6, 10, 0]
  - [4, 5.660044051423897, 0.08639575154558894, 0.611267270811841, 0, 490, 1, 6, 10, 0]
  - [5, 5.660044051423897, 0.13655184604253934, 0.7976354945459355, 0, 500, 1, 6, 10, 0]
  - [6, 5.660044051423897, 0.08531229471651569, 0.6106224401761334, 0, 600, 1, 6, 10, 0]
  - [7, 6.392476169080718, 0.16130836176622718, 0.9112650149005097, 0, 738, 1, 6, 10, 0]
  - [8, 7.284905353066784, 0.2300661059660225, 1.1176922081244296, 0, 880, 1, 6, 10, 0]
  - [9, 7.284905353066784, 0.16826338647999264, 0.9035524120956571, 0, 900, 1, 6, 10, 0]
  - [10, 7.867037807467217, 0.18392920047172484, 1.0767627396420985, 0, 1081, 1, 6, 10, 0]
  - [11, 7.867037807467217, 0.13350046617901357, 0.857441832426254, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 7.867037807467217, 0.10761398608046982, 0.798206462781607, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 7.867037807467217, 0.14975874243328527, 0.9342996371245129, 0, 1300, 1, 6, 10, 0]
  - [14, 7.867037807467217, 0.14556755143887823, 0.8226464395450706, 0, 1400, 1, 6, 10, 0]
  - [15, 9.194892883871905, 0.33232236947823024, 1.3300461962133818, 0, 1580, 1, 6, 10, 0]
  - [16, 9.500123784803835, 0.3848102308252654, 1.5115194607541318, 0, 1671, 1, 6, 10, 0]
  - [17, 10, 0.4135550219913181, 1.4851679849071546, 0, 1742, 1, 6, 10.01, 0.01]
  - [18, 10, 0.4413275314087263, 1.4038427476647428, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.3268165983094302, 1.1924101226618697, 0, 1900, 1, 6, 10.01, 0.01]
  - [20, 10, 0.4640295221978908, 1.4364344297085692, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.40639707951284476, 1.3966790434622203, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 0.45019063130972325, 1.2228476850136534, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5570154839636862, 1.587570786919098, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.6888940828689536, 1.656824838993612, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.5063806423579426, 1.6189815829720657, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.47226407328834596, 1.318402211392198, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.8021656818445966, 2.1286543070500947, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.9355100751757077, 2.0868873312727456, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.853354551118224, 2.02441625317974, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.0140346259889357, 2.2943343967281145, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.789197033878239, 1.8412127357935295, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.5721154968109424, 1.6265963305647524, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.5496162676680563, 1.6132671239720449, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.8206311667399688, 2.008677438757526, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.730955627924657, 1.892157650544937, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 10, 0.6821286866880323, 1.7450017193133842, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.824475235638578, 2.254248690079303, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.7390236964215705, 2.0974233437030496, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 0.7242854113873289, 1.721139527592877, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.6056119377975313, 1.7540290826580085, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.3961695139570612, 1.2532892091764356, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.48927388665735166, 1.427432531898873, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.7364818629936696, 2.00358456242407, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.5439530134626355, 1.5372763706934487, 0, 4400, 2, 6, 10.01, 0.01]
  - [45, 10, 0.5764630433437996, 1.7736176615020827, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.5936089232108064, 1.7513660135192126, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 0.5298776701083238, 1.467630509349157, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 0.5770303407411904, 1.689595497060694, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 10, 0.5085715711299365, 1.4365202450967027, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 0.6280650779469849, 1.7427768258889258, 0, 5000, 1, 6, 10.01, 0.01]
  - [51, 10, 0.8295383919134381, 2.027067065191501, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 0.5374971310197946, 1.4763709842372985, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.7126343153778469, 1.8513069446862886, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.8607580444978798, 1.8732800287616145, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.6972786013697196, 1.7682810925225236, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.713815488149419, 1.6675252887659677, 0, 5600, 2, 6, 10, 0]
  - [57, 10, 0.741344012734761, 1.8492539122934855, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 0.669090259661814, 1.649676620155187, 0, 5800, 3, 6, 10, 0]
  - [59, 10, 0.7434599824656029, 1.6479180328424652, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 0.7867076253671508, 1.9462716383345589, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 0.6944462967678657, 1.7345111101384858, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.9199768280452487, 2.0412349456521235, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 0.6872958445418026, 1.6661658848293852, 0, 6300, 1, 6, 10.01, 0.01]
  - [64, 10, 0.6244752119511303, 1.5594283980865444, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 0.8068841184484807, 1.9121438647719933, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 0.575723244576054, 1.6512893188868365, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 0.5089420294452114, 1.3738261909986544, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 0.6279316570567799, 1.5936296863407078, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 0.775832058748753, 1.8021394241970985, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 0.9915924845192521, 2.293586215641749, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.3454852828865982, 2.5880352695111726, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 0.98752975629904, 2.2704474600389912, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 1.121688046627487, 2.570222351928656, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 0.7427207479922245, 1.9334228439816767, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 1.0302682785017914, 2.161742595680427, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 1.0738082910585967, 2.3103498823136093, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 1.503737321706553, 2.783372551105092, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.4663603287109799, 2.586522185337383, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.5881662848543057, 2.664960551708187, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 1.34798350914619, 2.736228713864724, 0, 8000, 3, 6, 10, 0]
  - [81, 10, 1.4315147149165623, 3.0960629528201937, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 0.9780943659926639, 2.2487378515978618, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 1.2433133644994168, 2.7402479689379713, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.424920284252845, 2.7918475284417466, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.600421168818818, 2.793931735350454, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.7675809469720916, 2.8691507674019636, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 0.9290510465427638, 2.100260259532362, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.7431101378850458, 3.0861455019756914, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 1.4653230023758708, 2.63637415860522, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.7338049904933406, 3.1748106770453415, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.8165526513396808, 3.157020237989164, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.5635710456412288, 3.051916801636795, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.530686519311806, 2.7748787426015524, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 1.5222788599804737, 2.8435212809751347, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 1.752024609016639, 2.9432935150625417, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 1.5546169512919779, 2.675586207817396, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.0655923663429823, 3.099055935167772, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 1.7541630400339614, 2.907251021113719, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 1.3220652756110627, 2.58483012598542, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 53c1a2d8518f4d1a
