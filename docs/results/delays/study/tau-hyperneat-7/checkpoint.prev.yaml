taugait_checkpoint: 1
generation: 99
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

rng: 14315508181157554674 17670672628021654190 11571178228440905765 16329119625645325536 16601019762691580157 987751771575431355 14931715237664727428 11541112437061403773 8535874109320138552 3958377679667180711 5052529942109896132 8043127304566158660 17052760499055717530 11033998819399478685 5661596784298707744 11472803630858825160 16402383089620556824 614752425222945959 297053026389004835 3278291458376230081 7498245485929491459 7129942030616166806 5425832379258473342 1902462120156788437 314518168907518611 1351882623159013100 1215740541407570831 524026618090270530 568647349908638267 4296184502327387923 2199133415644069005 3417817349252210110 9190142280068915918 587781503640493793 12025747344129724372 4326937139189908832 5243807169361994087 10713626646293916280 1669271984285308423 5142101698982707647 3813999955840775051 12029518429093226480 2082451536683479203 1507067333204806997 9142924056751951918 13422656251956537195 151856992405550748 5453691693588851125 14107050342295178579 14192646360400829597 12265809503381626678 14240700017806819518 8652351309681560469 4814952083336377863 5738668813497079793 5045700304512612656 7862778196704543285 16928836736754443983 3352908473796519572 7860935785599581313 14062406126703580997 17495971859869659904 8056576937520917212 14581976361555661504 10705400719509986280 12520989963585313137 14429501263673643420 961226812344821841 6723718917881381385 18109752694608695423 1467794049159611578 980875300847923477 3963976865206399011 15188734940542726919 5544455679720122387 5905751036040919623 10316430076963623244 9285798247389837101 2895015101450371601 17784070350831070538 17374757337557226500 14394696333937871057 10084202477318187954 15406024889618028646 5358097707413097123 345821249420304449 10578807888475773288 13919407301667989299 15488377362257963997 14847611798091655665 8965240680815794790 15328396114097909811 4150656683133401115 16494939806681289064 2850531361909083598 7459523184712413831 14951108552239172507 6869636577216839538 7843472167035277950 7714231783249758429 10661476478456090112 1902720695468800988 4627525098627865304 10711954800110876655 13291494731528829754 687947233125407839 14825418855602984990 4672048941859929405 17816499532743308368 479810372111556801 18414377054849318103 8447427246412028191 1205118382144047312 1130132721204284272 11624115367090324485 7971740857830934995 12128080036550709900 16629757444966725784 352325985648463431 8956702121223219645 15816327138813781957 7153163170871289084 9513779088724077734 13630250226931118661 4454163904966933482 13236279175921447371 11355023262387051357 8348561690942650014 16079808342289710382 5948678613070368222 14298931281369068372 8758829227863572712 2243821357169106106 13145442636420949244 10847501893092112321 10889417494096855770 7856782768683228195 10685279901214099726 1737176906399333914 5460954089037866713 3623634722143596329 13161962138625748775 4025929650621259796 17593583325637681887 3445315518786006711 14458892864875817535 16076650061945919041 10056681415107328270 12888503586423458827 17265596837637495685 6380757874049537729 11098867460644195816 395006807939073398 5502385156366350817 12316154611470140193 14732737075213120736 15496248425256683620 1973595401077858444 7113224782709745899 10719677392988674939 3146374520592559249 3945025930304994376 141971022102826111 13372100334653571608 6956593966820251895 17832353699269109135 16157784970149723645 12210769245288982710 1317645658606028362 6234062835821954993 3242776054284025322 14251623583102693945 13157464429998594391 6102086367132046411 8211286615686691844 16302122847166885542 10480905466144171217 3333613257867208849 18108641431749673001 17757889992415883956 17354110660900259613 9827730185571048460 12025333978013221762 3939323495029233816 5317602368286642352 4646202395906845730 16552390272433909716 3102458146020735561 13985865225570925093 12192905953181191238 7702800827712197391 17923775984392866827 1324184683825536220 15841532986691747940 17094213956935257378 17528815155431082877 9576321773370557701 12374845878612526350 18139845830842888181 4255472768261014272 1834115513148119538 10242777716537803111 13805839417462279689 3892111694047958261 1296559895675725992 15361015951009108312 5770381554928519457 9745155098918553353 14628361879053980768 10340095504168270818 631074536826842722 17152321389321624887 16509168571706324679 5846508800637644225 1449635918376679177 3663425460802099589 17698109252280837122 9527641282980589349 2409020687929596486 13515787415523912840 8044799838718862377 10258079727729757691 18205887914078850269 7049993294317484640 13148892236143150223 11927441104231258180 14960797348302000528 2686224222173686775 8978493730880164935 4866868109825966669 5076326639427772767 2729607232504652380 8059058274425055243 14640521432593269303 16546428734123498992 17355573228326636204 8652004126204535233 17660577141799646583 13259222880492152093 14735395355059339487 14675591590286841202 5639538260636128992 6816126250043226257 1901981335404161303 9725529508606437973 9570594516472518653 6576676659570727052 2877415921632180007 1532339501899726565 979936730727778555 11244748670305217549 12936240974715508030 3507132126968503608 8379570626795802606 8927687084828545509 7617898914894183514 10914225639438372648 17799400125884556444 5042399595758087878 1055876240632805828 12362023307244019888 10985961119205163878 7159669513689941015 11056911350133829095 17672228378665520251 10461710211016598153 6892170072539184187 10203999375963383329 1099743265367030558 944270347027329377 12493556410468168848 3443714888154356443 13806206918362215068 10710122002839204834 10660535226565683320 8741060121510701718 11434122592882645627 10136361887695172457 1175075044708922349 14193219075363347671 4056282339023382450 17761739242274882840 8947064757515616918 15669910981662496127 9529187451993341152 17766522818288561335 9856927245786991886 8350280079712903716 6380892675688791777 8038346426758720267 5177273290399786175 15415636417301356262 853489525775569425 191509706821484699 10102017538594980818 8437910346997646492 10149488046172574473 18279415101134967636 2408476097489588811 11563799686463703378 17281811348218761315 16916566221178854064 661399300042700338 14955434201581847827 12556025917833169024 17633836618123114091 4078001266514033072 12455193581974545548 7760374396027357108 16895993653352842612 7794483330466894389 13007732795613782041 174
next_genome_id: 10000
next_species_id: 152
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 10, 22], [9, 6, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[1, 7, 11], [4, 6, 9], [4, 7, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37001017459535557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8611714210014528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.773037176963556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.698083454786226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13626465345312416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8735172454117671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.606523751808005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4600898607358202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.515037516203768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7172873348945006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6256637939679691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.235460281346494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1214491284161075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01972996823508044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5329171835141867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.014621729745769085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7207523247346711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34383922913644605, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9331887798523602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.408416940459806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40710175905415613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0142965968875166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5790163011682703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23813064678577403, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7535832088143504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9232227390394043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.759263872272721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8879091915265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2080611223642193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46764859285239607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5843114020283404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7327730953295771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3986588669433537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8735172454117671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.606523751808005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4600898607358202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.515037516203768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7172873348945006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5153786181530124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.834418712083293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1214491284161075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5091256307345474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7535832088143504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.343917727245167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.82789989068837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.135954371758291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4118169542876876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0608754697879095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1079460273528348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09564316889771363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3465714202294523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7525038609467456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6130998766283771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7138287846424165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9173730838836633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.455811344089303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052846037157978976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7162172784517977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46764859285239607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6941231382720434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5063905227367105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0610196203888345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3986588669433537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.795770780219776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4829165774481774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9409712040959783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.324718503033058, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4227039141294517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7141976641953682, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5595078721369009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2821721045341947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1293105980240477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.82789989068837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.773037176963556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9331887798523602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6971312359167487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1432006769083891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9688187494057828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9143551318655794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6676949762869895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0415328148517724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9759632968324206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16706661926096583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2867284038962481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2691049480461474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6642659581074685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1229954098143544, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.850425902842885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3169832193234266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.011614879881455265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3986588669433537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47362396652386135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6460615151311573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6665889944216901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8611714210014528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5432621313234813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.773037176963556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5628003633216823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.698083454786226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.599282657768987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9564856249590297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13575531926881187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6740517829173813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7050531793197722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7660183417705447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.773037176963556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02178729130214152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18663545334338577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21262836151704767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40949560826714904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27268713089240626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8502109485811404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31815169359872675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5256687776987492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16706661926096583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.476791305446935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.747363644724494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2917893120731137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7875697305297793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11345373302140693, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9331887798523602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40710175905415613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.637359820313227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5860908904771189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5852938105391963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4324345453624938, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7535832088143504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5177033439230238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8611714210014528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6637692230259007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6154353528463632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8075373757799782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.698083454786226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.387648291671162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5129761589511324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5063905227367105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4415847905619203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9826529210792927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9086082136020919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9911128580304664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8611714210014528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.82789989068837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9331887798523602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.698083454786226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.038608326194236264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40710175905415613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9161663219208307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1050424693939487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27766018603495485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2582631569348774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909869865100629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.606523751808005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5177660883985782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4600898607358202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4447480547054452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3268040554634877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4826343002652618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6256637939679691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.834418712083293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4753106444800453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569436507820385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.181005404962872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7122848052970698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03439864677478288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5617685302923812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8611779446806583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.82789989068837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.018806623019740898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46764859285239607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.798516678596435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7309794203532614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4502727463829597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.147519895705255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9829356728059127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5329171835141867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16706661926096583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.82789989068837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.591948502941956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9331887798523602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5762445190069925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7457747690170486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5063905227367105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40710175905415613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3986588669433537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0867787274359606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16706661926096583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.609278752105824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7051276838701284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0247531237539478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5346983045653841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11573481661761376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5063905227367105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6974650555712143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4669140002228653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2787860031000675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16706661926096583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5522257475980984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5865058528126368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.82789989068837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9331887798523602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27936632731311717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5146266608717156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3986588669433537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6108850792195609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4653671126143597, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5037439444322758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5628004070955377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.585823229997873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.313039039668882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3695330576854408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.278778874608756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0784424001665505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5653857298055867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29028423626006467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9043546138505252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.623085627733572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0343403849820874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968071637984675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19893147682675982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30540727264664314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0197280522249044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7608860100239674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.023032500692618085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1422324542054318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2177504846737579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508099749248163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4131901544552149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3335396107299062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4579753491351526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7290838190335072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.471606268078529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1848217401847645, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6571294488297728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6864704104080244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.90542016240886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8714975642776248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0498367042776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27780474574439395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.140571733911459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7200486965977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35299639571870367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.446656214031015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49537033211766635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8035143439022843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.830450642930559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22489835870560582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.750849988408471, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.64750619304796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47877654883276644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.177522495663727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7050965425676796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12176321093239761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1685078807004577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.317167206567446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.078801897186062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9141848130727646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46262246790307227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2883241852895207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.935379805065907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.625974045484149, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5832578814167281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23805664686119088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4162938852298206, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3966628664059302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8747871481920351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8458833917270326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25278096931416794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2829863064791328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7472663592335171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.017547769573924787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6914489161623423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5649250659464773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.320531451569962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4016813350434707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24929103673498423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7664440556595682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.699019658930787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.931316342777434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6227512019878443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6262691353338384, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3379067837949282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9779693634519708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18498144952694884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3198151101397526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14260211495498612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.465471243729231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05183180925704578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.046418847243129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0513616930961889, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1722250363693036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19220052507721722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4350150952931506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0434385531326131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3181513184202314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09295176036688035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.891828095101768, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.455236546659475, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12506820813673192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8699750463910815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14346543527864097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.943547306356994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7401954882374876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7881468153634467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1324877924971355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5563339685865656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05625361528122391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4409850396564664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3820573356593333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41103977372432166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6748193775786886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18505397780231034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9062897227326467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.449572893135601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0663382070813936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08200936449666107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7203421973835984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.391383655301617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.945623080038663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5633860803881314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6812668275729314, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0402416902854434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7500877529832519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021523080763305558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.466617835672614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2288447022365632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6942925443303618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.037808822101607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5642152588137394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2558824243675963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.061863959444604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25018222142930047, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011070323721752762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.725484301556664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1065217139943263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003952484814349955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6304893323776852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.570618290628289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6926336372476722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.076020035612527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.257201930752365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2901053049904783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2102187037758505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6276164677911433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.453520921482586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3325092172638973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0402416902854434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7500877529832519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6064758370508603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.021523080763305558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9033661423777745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.466617835672614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4276955974178975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6942925443303618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.037808822101607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5642152588137394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2558824243675963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.061863959444604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25018222142930047, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011070323721752762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7500877529832519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5676257816807646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1452309325020016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6304893323776852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.466617835672614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2288447022365632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7778651108893893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6942925443303618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5406293183750197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1391484233825013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2558824243675963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0483624111244296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3867807628325264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29239216138016166, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5957803224170064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.913262914252396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.05579706398058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1452309325020016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6304893323776852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.570618290628289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2288447022365632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9304437429365628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.076020035612527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5406293183750197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5642152588137394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9243957217448506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3642757128480616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3325092172638973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25018222142930047, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6849075003134273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4283512090948434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44210161808124865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1671134665155864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1452309325020016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7840825848707506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.570618290628289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6926336372476722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.076020035612527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5406293183750197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8859644345942717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7776405471212307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.453520921482586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.553891797217934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0958645861873286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.240888596091423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9245080482220743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2682254237778658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4281926628844911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7481982453321536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5254082365857123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4738698956496465, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5269233434632576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48234980381985193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3815240110250484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7147347910348938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1114764402003066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5759200876227413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8909016087736106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0698361590710184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.926995014667644, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9157724271694037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.240888596091423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.357024943352028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1855540433851757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3362208387406853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8577784664805024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2693359594641893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9086761592486636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3431296343222703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.694585284377531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8890609425796862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.970624903529147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2870208752610783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48234980381985193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6807923127302216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20187956117503214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7481982453321536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7467625517664136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5327009285429074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.32899181640835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5254082365857123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4124805796320863, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.109089714062447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48234980381985193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08358342214012404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8957960542669157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.627198402040296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6947491705325881, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9086761592486636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.022079557177416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9245080482220743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7531133361891428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4352241230771807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4782851473244323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8872932795615776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5676777882418167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.8139771415251955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48810503663525484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9810429058565003, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05694489352614007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.032912096862537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8738868213416779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9661447069900637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6384073480160537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5067084463805482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.627198402040296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3513517035360055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8909016087736106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.338529390053111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9086761592486636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7166400121624958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3158143151945586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.575069929865755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20918927752298627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.627198402040296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37978364596428404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04935165707350864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.57262309450664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19041426133088746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23229120229021594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.265485934705315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.022079557177416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2286911832937326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2682254237778658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4782851473244323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3205159608136956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3827307618747708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.08047428158365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47390017795706063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4740768920967204, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4997465393534402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.734251960019294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3490301584481372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48234980381985193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7051050178042424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719367802249851, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4782851473244323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8957960542669157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3547770298418898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8909016087736106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.393233738761484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3471767534719019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4662760317393176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.407688609862395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2751195186379642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8957960542669157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9575072730677865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5013983672308537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9086761592486636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46708377496071984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5725821593143758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7123146208095452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5772015651434441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.651114628734265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13441427785006765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2487453591843058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5343228397303856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31852485577657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3051622443143184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0066809279366464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4740768920967204, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5725821593143758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.044237753923244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45517282326464387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3205159608136956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.317268746669578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2693359594641893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.08047428158365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5002176609978515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4740768920967204, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15169214406119075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24685496419843367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09799829510262881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.463340004632457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8957960542669157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9584252970302829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5420597014498034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1683991127992896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3899623266976688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.983340056158345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5017965772136372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5701107357003696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8738868213416779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7358914929294151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.44754411062437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13186227045848514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8295946994041854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.05246532888186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9086761592486636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9232767951425573, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0877233184443955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8957960542669157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0874018120918931, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9086761592486636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4976209583835871, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.149980652567313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2409223715263265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1811299207959201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4782851473244323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3205159608136956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.289292007513703, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36707183083738276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3657844868545674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -7.044551653124106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0698361590710184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47390017795706063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.098591345719134, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8781353487738718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8738868213416779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2865401360304958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8957960542669157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076487759651385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2693359594641893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0698361590710184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8553830203115933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.5481901083462954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4796387472727591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.462768882142094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0654448775194814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29538203072943386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2693359594641893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9086761592486636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3149376326629114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.462570503463132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6383771461493626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4268779899558578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20633633057104012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8979346956728055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.845351257042245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21710103562704353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2658222351710961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0958645861873286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18826525099429214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.240888596091423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9245080482220743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19723790709518357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2682254237778658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4281926628844911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9046060862954131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7422037862959104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5788699916004265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.515842316471884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8320703030532979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5254082365857123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4738698956496465, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7030693050981587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3205465191226597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3063440582173804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18003936885722233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3214495530632314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0414138430135065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6675296007880156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4034851953336529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3133404054780294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11127953413661956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16458739433382952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0850663148792086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8706822852846838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3501048843612153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.657659388192049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2157932950616805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6087143194636258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0051073811283235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6139887962794282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5386117951164755, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18464387640554802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3205465191226597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9542645329246797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18003936885722233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3214495530632314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0414138430135065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6675296007880156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.002408595657588941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3133404054780294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11127953413661956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5160581562262447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0850663148792086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8706822852846838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3501048843612153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.657659388192049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2157932950616805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6087143194636258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03287391629503818, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6139887962794282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5386117951164755, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18464387640554802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4268237718812853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3063440582173804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18003936885722233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04107641808899143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0414138430135065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.270721990810182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4034851953336529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7843907264563532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11127953413661956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16458739433382952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4812879866041604, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6937728033553925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3501048843612153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.657659388192049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.632871322397486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7172583107946586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0051073811283235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8710975973163204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4817256085977964, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7030693050981587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3205465191226597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3063440582173804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18003936885722233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3214495530632314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.762895750615696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5639945191518578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4034851953336529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3133404054780294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11127953413661956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16458739433382952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0850663148792086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8706822852846838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.021284076296820498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.657659388192049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2157932950616805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6087143194636258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0051073811283235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5324942421295702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5386117951164755, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157916975423388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0097264160103694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.010844484219197079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.023916523048027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5335034304247863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.2919924827789835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6729614938363793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1263149300280415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.583804171117083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5292547781970078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5518950006252314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4028703093021297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.349883540478694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7459069351206621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6271427290541209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6472337855600863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3803176537022239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.813438839802979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0715757906172674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.510914848225608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8397674504060513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5998961069147454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.217190897309905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3094979738684542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5985277736095895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1745223970422589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2980064877766655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.048137586863161386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.934242305536898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0343778891902289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1263149300280415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3941503111692097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15205159455783473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8559501466857176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7487627930663694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04780350066075678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1263149300280415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8000399233299094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.842923985424953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6134032671518503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44165018660400923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.393550385958412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11109524758417492, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0793268212375629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4528685827918144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10502304758847773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.01926194865505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5695166126478021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2707918334681483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.202714360424142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8788414622448604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7751568602574679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.952780502520854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8490468128977467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.312626165164949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3728647749448353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1670802673378646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2898342669869791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1263149300280415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5298420208308694, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.869506155527123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11244691045882838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8636268974278152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.04382164679013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2154252155518104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2561782100876686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16537016211056854, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6932725119843939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4206228233802969, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10328497761684785, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11244691045882838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7374359184874253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.04382164679013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3896972723359102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.4690598431768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8317047184134085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9049859123869464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7814074832174787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10742847944828386, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11244691045882838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.04382164679013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.516205451327796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3003481911612053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.791328614967862, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5784301563033304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9160941541826593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9812859236805771, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11244691045882838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.696702660322346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.04382164679013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1645128074658597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3374264362043171, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.686720255262446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.459618488114952, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30989345844090965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6149904510395348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11244691045882838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6251129552522172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.217869297761243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04948671849535202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.04778941177239, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07821073574922532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25551113733200226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8317047184134085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4126138849386505, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14186654560850315, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14384748064959813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7362998449157676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.135853835813978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14186654560850315, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11244691045882838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5420229124088443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1049132009045763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8317047184134085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6953190380383578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9792154803818494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14186654560850315, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6554164816885515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2862242791522831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4388240579640821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.009245340425871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8317047184134085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8576658722619819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1561806291084533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14186654560850315, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5697523487738854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5249745477404587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8275926140845604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5834723772692114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10268146369637132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.08283522632479, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9524230623722901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389232364061392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0828768000389504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.130547097334471, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11347217256249803, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6324983498477263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9777414917043992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6671892895185225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2976648452838333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8102980823244813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.04382164679013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2792368251190548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4700281219571945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3277736305483803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8317047184134085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6470484459558374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4064152974484261, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8520566523892287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2461561301210535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.110902354859582, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6938598249431454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2633875492625801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13983622461053724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.843926028655477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15038122107385624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28082759483143127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.161013743302326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5627574370316224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8876951227551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9836896313354911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.368164910715684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13983622461053724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06335753602269616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6764576379897324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0837107124933003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6103260041966907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7628726057719701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.956239039021711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5208879764536656, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0609796351879013, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9836896313354911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.682585013100852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3028931188477491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.372826746187813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.301551665839657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2823418598733798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7906491080391604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18676455620275978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3514175843160423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8683673168195244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9836896313354911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5175423797248395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3710468686924738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.843926028655477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7968358105403276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18676455620275978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.563719716700207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2313591502315993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7411728468187234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0814050727921614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8169075603622653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13983622461053724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8097532071045415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9258241734528885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15038122107385624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18676455620275978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12113269248621483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5790163011682703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9836896313354911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9444250999392249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13983622461053724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.843926028655477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23220071216008709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6063362535306951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6806193151272084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18676455620275978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5790163011682703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8948971395243913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.022079557177416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7249133484523458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7648827975600099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844390547910381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7923386239695344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8497669441760285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3205159608136956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0314479544752313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.751382206792464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8909016087736106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.896175736238594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.598784642042829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3554728675197512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4738698956496465, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249856676481075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8901087771764346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9741000958904601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.232954348677249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2640676479598723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7422541081346485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7926935963484386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7881430788240438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5790539655443949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.540263509109831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8775992525151777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5076411857897807, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2475980580768109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8759785514528293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47390017795706063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17840186195718483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8948971395243913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9741000958904601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.022079557177416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7422541081346485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8668476570812852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7881430788240438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8497669441760285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3205159608136956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7919122454509832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3767284650797533, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8909016087736106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.681353405266258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.598784642042829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0525478902627554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249856676481075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9741000958904601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.840523777629871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8212221853562174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 6.232954348677249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8592445074515571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2695859368312945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.221557501787313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7881430788240438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.540263509109831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7919122454509832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5779482428385834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1418315955730622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -6.113883989737529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.08047428158365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47390017795706063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.832933401113415, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [9900, 9901, 9907, 9911, 9913, 9915, 9971, 9974, 9975, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9992]
    representative:
      id: 9812
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6311725944848448, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6791276726648192, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.11244691045882838, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1706191732463442, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1764123775342588, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9975852447067832, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.799645025326346, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9051566335226662, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1517196796774203, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2474445893696704, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.204644466547847, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9134682217065805, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.420741782524108, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7921722045844868, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.12772091379208872, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9262290678597147, enabled: true}
  - id: 125
    best_fitness: 10
    last_improved: 85
    created: 84
    members: [9923, 9929, 9932, 9935]
    representative:
      id: 9821
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.20115753956286855, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3998643564683957, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8768974076818378, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.280534051255625, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.008157822564911987, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.910981580102587, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6482627415211187, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.395163315852201, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2537609485968605, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7936867722804961, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9437972896699367, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.350775573398378, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.211501793560505, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3091036294898024, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2122267668952498, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.818414031088537, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4173181978755347, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.38765550159810647, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5258648804111219, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 90
    created: 87
    members: [9903, 9905, 9906, 9908, 9909, 9912, 9914, 9917, 9918, 9919, 9940, 9941, 9942, 9943, 9944, 9945]
    representative:
      id: 9895
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.011070323721752762, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2459890705215773, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.44210161808124865, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.744024387866365, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1065217139943263, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1452309325020016, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6304893323776852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.570618290628289, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6926336372476722, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.076020035612527, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5406293183750197, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2687395939885543, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.0587898369276707, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2102187037758505, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.6150173661955352, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.453520921482586, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3325092172638973, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8357417386966177, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1663228267226923, enabled: true}
  - id: 139
    best_fitness: 10
    last_improved: 90
    created: 90
    members: [9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9996, 9997, 9998, 9999]
    representative:
      id: 9849
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4314721192173074, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.867778628184543, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8859349892687964, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.638010684271336, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9855359525570173, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 6.022079557177416, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8873870476976372, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8522255575740703, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.18567368934743111, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.279198579488849, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.3205159608136956, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5634444788525648, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.520984805220989, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5223821961966827, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3879656502011355, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -5.508808652033809, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0698361590710184, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8121817576612034, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.594891314756329, enabled: true}
  - id: 143
    best_fitness: 6.475922790338569
    last_improved: 98
    created: 95
    members: [9920, 9925, 9930, 9937, 9967, 9968, 9969, 9970]
    representative:
      id: 9877
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.12946787560541662, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3205465191226597, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.102956349281966, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.49864757227192735, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3214495530632314, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.0414138430135065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5744224029529974, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4034851953336529, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2494953874242884, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.11127953413661956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5160581562262447, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5304457227818218, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8706822852846838, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3501048843612153, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.657659388192049, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2157932950616805, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.6087143194636258, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0051073811283235, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6139887962794282, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5386117951164755, enabled: true}
  - id: 144
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [9904, 9910, 9972, 9973, 9976, 9977]
    representative:
      id: 9801
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8128866119835877, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8769605057016772, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.01719554114904681, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9640878765341063, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.241142822308932, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6956162488817864, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11807306696518194, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9303856950941014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1887897626911796, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.46716637487706025, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5714079051088773, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.354667442363386, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1029099310687476, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.854960164592299, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7326192217194452, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9037847235020229, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.270538786258274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.024442287051294254, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1263149300280415, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.20766942995517665, enabled: true}
  - id: 148
    best_fitness: 1.4067701926287162
    last_improved: 98
    created: 98
    members: [9902, 9990, 9991, 9993, 9994, 9995]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2837545481123622, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9571383006463587, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9765416936687925, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9836896313354911, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2115923186759643, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7235986090892776, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1748249841509877, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.13983622461053724, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.00753212087824684, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5566811846288213, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.843926028655477, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.15038122107385624, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9056532169433607, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5101296639640617, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.18676455620275978, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3249032127510447, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.0082332465576442, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5790163011682703, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.21481823482843598, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9916]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.03439864677478288, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5617685302923812, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.25099335497478387, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.387135554384313, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7575927926927892, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8611779446806583, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.30550626889015653, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.82789989068837, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7842483076281488, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4715914185255591, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.018806623019740898, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.302292057332301, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.46764859285239607, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.798516678596435, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7309794203532614, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4502437281830665, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4502727463829597, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.147519895705255, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9829356728059127, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.351425651602582, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9921, 9922, 9924, 9926, 9927, 9928, 9931, 9933, 9934, 9936, 9938, 9939]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4720346904263927, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.739362980706122, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9941814673931322, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.23448230164040218, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5037439444322758, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.7480504824966747, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5628004070955377, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9030345458458173, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8183802136512113, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.320506664120148, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.585823229997873, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.20120079775905375, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8295579545652646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.271383297055608, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1706339729955597, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0358866980460517, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.3196573292454543, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5289989840481611, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8247786257349996, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2431287006132141, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 495
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7154724532022283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16842772207783496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9758396148832427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7934105579718683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8143682691901567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6906561795117242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33573602144350434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46200827307246034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22388090670642313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5577990835891088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7171292555476915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1537456569883454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2271358270439935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8566324555610094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49006654293808993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43560668565919286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9077020431041463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.751475455661905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5782808221459098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5638762465532483, enabled: true}
history:
  - [0, 4.992155354079784, 0.07072379862667398, 0.5345490270426279, 0, 88, 4, 6, 20, 0]
  - [1, 5.045234774094885, 0.1476648721367901, 0.7426410512721179, 0, 172, 5, 6, 20, 0]
  - [2, 5.045234774094885, 0.17998793721605216, 0.762664757765309, 0, 211, 1, 6, 20, 0]
  - [3, 5.045234774094885, 0.08276831953659414, 0.5303060660129354, 0, 300, 3, 6, 20, 0]
  - [4, 10, 0.196005774595006, 1.1491904084695497, 0, 495, 1, 6, 20, 0]
  - [5, 10, 0.13698647532232164, 1.0220799014707083, 0, 500, 1, 6, 20, 0]
  - [6, 10, 0.1773741933950361, 1.0494995282225568, 0, 600, 2, 6, 20, 0]
  - [7, 10, 0.21222032688648562, 1.1019491413958324, 0, 700, 2, 6, 20, 0]
  - [8, 10, 0.1721995232951038, 1.048822058139897, 0, 800, 5, 6, 20, 0]
  - [9, 10, 0.5894417206142974, 1.8869757185142628, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.266349274812368, 1.1303082088614003, 0, 1000, 5, 6, 20, 0]
  - [11, 10, 0.3495746194811031, 1.3408221792880632, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 0.4011335464830376, 1.5741647635164877, 0, 1219, 4, 6, 20, 0]
  - [13, 10, 0.4722044429043061, 1.3880642387291386, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.5507076809915654, 1.5655447801914397, 0, 1449, 3, 6, 20, 0]
  - [15, 10, 0.7030048548807883, 1.9605596518907198, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.5347070202436559, 1.319495378777508, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.40336669138885717, 1.3817270425863721, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 0.7171597255569911, 1.9995282514817072, 0, 1815, 3, 6, 20.01, 0.01]
  - [19, 10, 0.5315048123346523, 1.8546347868104824, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.35706505208210104, 1.5830412077020743, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.38090297028329145, 1.3875038984554875, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 0.36594880314763595, 1.3313138550213512, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 0.6536502149767799, 1.880001671091117, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 0.42534028141564073, 1.4633249761537788, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.399970528331304, 1.3741168724464234, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 0.5775801708856114, 1.7077573431146624, 0, 2600, 10, 6, 20, 0]
  - [27, 10, 0.8328675943661744, 2.1789276629034955, 0, 2743, 5, 6, 20.01, 0.01]
  - [28, 10, 0.5893472553473069, 1.9723182461041715, 0, 2800, 4, 6, 20.01, 0.01]
  - [29, 10, 0.65921232618335, 2.0300662345568536, 0, 2900, 3, 6, 20.06, 0.07]
  - [30, 10, 1.0958623306098247, 2.368671181481958, 0, 3000, 6, 6, 20.2, 0.13]
  - [31, 10, 1.1129845723534166, 2.5012707166040533, 0, 3100, 8, 6, 20.01, 0.06]
  - [32, 10, 1.090863702629394, 2.574615137749015, 0, 3200, 7, 6, 19.96, 0]
  - [33, 10, 0.6666364557780685, 2.0748043832623915, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 0.5993452169453083, 1.9165539131478924, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 0.6887469175490979, 1.970374339082927, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 0.9677454237075784, 2.4300833651881564, 0, 3600, 6, 6, 20.01, 0.01]
  - [37, 10, 1.3494751726015723, 2.7950534656354766, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.376286855248058, 2.7443040095609894, 0, 3800, 4, 6, 20, 0]
  - [39, 10, 1.4087703826707545, 2.7963639236204823, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 1.118153282385942, 2.3878698111557815, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 0.9738782273864349, 2.4764132551851596, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 1.3808197361627759, 2.8130306970961887, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.0856723555171666, 2.5088555147579217, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 1.053261839227506, 2.3371033483622066, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 1.4018332295121865, 2.874393130738598, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 1.0854903749012508, 2.499119648388245, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 1.460011289623236, 2.8053840339750353, 0, 4700, 4, 6, 20, 0]
  - [48, 10, 1.4216739960542333, 2.76472121044471, 0, 4800, 3, 6, 20, 0]
  - [49, 10, 0.9617788903245926, 2.4114571604021213, 0, 4900, 3, 6, 20, 0]
  - [50, 10, 0.7593545212057687, 2.1160643270685107, 0, 5000, 2, 6, 20, 0]
  - [51, 10, 0.42163081950030445, 1.5515763077917628, 0, 5100, 2, 6, 20, 0]
  - [52, 10, 0.24003329491517952, 1.131306270727509, 0, 5200, 5, 6, 20, 0]
  - [53, 10, 0.4981759059130508, 1.6467895452341035, 0, 5300, 4, 6, 20, 0]
  - [54, 10, 0.418512877394318, 1.4757148563069673, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 0.4405817094624331, 1.539867782667301, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 0.5641535449558333, 1.8174408242170668, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 0.5293712536033329, 1.8062046352024625, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 0.33807362326068713, 1.4937656241659163, 0, 5800, 5, 6, 20, 0]
  - [59, 10, 0.3845837691935483, 1.3118446456689874, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 0.6136685714453742, 1.9993542929168462, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 0.7011038734459231, 1.8388807969214394, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 0.7633990960800741, 1.829246719793704, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 0.7330274030108026, 2.101581640989759, 0, 6300, 4, 6, 20, 0]
  - [64, 10, 0.8689484607082097, 1.9836653265215145, 0, 6400, 4, 6, 20, 0]
  - [65, 10, 0.949444696468107, 2.0686451697294403, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.052382557275836, 2.1816529342632043, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.1810680179317148, 2.560185207570798, 0, 6700, 5, 6, 20, 0]
  - [68, 10, 1.0107869894386687, 2.3490116711944067, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.0084777678660195, 2.446823358675066, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 1.7434988915064331, 3.109578379609875, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.7352656355518044, 3.0623157841349373, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.4817033819747072, 2.9985329158569294, 0, 7200, 5, 6, 20, 0]
  - [73, 10, 2.178299074238644, 3.5433865503834436, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 1.4437124079843155, 3.1886858657846715, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.3552678562291192, 3.0534354738770464, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.4734879437959847, 3.1160913112320245, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.5928269021806845, 3.3993092746802986, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.561285044767267, 3.2214217590494947, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.4119372662530696, 3.1213221700001927, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.3582266263686607, 3.040181292775896, 0, 8000, 5, 6, 20, 0]
  - [81, 10, 1.7931595867787997, 3.214764185126199, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 2.0408141877203745, 3.433215344850024, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 1.6125143097311467, 3.116167369182852, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 1.3565881106610171, 3.011553810872745, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 1.5282782194888593, 3.0859167997848402, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 1.870353052591718, 3.3502607709906864, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 1.8049058118805856, 3.2576087283036803, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 1.537034559829506, 2.9976461159319303, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.5067769511681701, 2.789605913825557, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 2.055447337978143, 3.5365382952204523, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.4720413598006565, 3.0922197870401247, 0, 9118, 7, 6, 20, 0]
  - [92, 10, 2.3986646572156602, 3.7588914029877385, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.9442753258644248, 3.386637050076182, 0, 9300, 7, 6, 20, 0]
  - [94, 10, 1.8965673947838362, 3.3424408177999383, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 1.603239312891138, 2.9607546940975116, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.7292617430775883, 2.9549733516199193, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 1.59142347486454, 2.9879474485111306, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.655951607687891, 3.1382854273752376, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 9b715ab857b7c37c
