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

rng: 12506096057772067440 9020531466100852777 2282645498736410959 8420608485037103598 4315805954868948127 974819876750203246 9336310658766697878 15681921286198507067 7550278583987015335 4982615088171495815 10824067712639213639 2572871601720704786 8907834920483387816 14864678732581265544 13781272091676469816 14287688054429298331 14043856351952294908 11967496798787065413 11294388323121239157 17560967657662271495 3874578428267473147 14756607284579668876 16257453255455125194 1939328440901769124 5665364146748073730 17466023984996855027 1309737058682949446 11138949731623110799 11855932945269978723 16801408225431582803 11208349359078515039 18073452630729790793 17535017779970321102 9170513217250949233 3235031946078508521 7066331945353650491 17429882228807081539 6005110104587630096 4349807064071905280 9998387751299279332 16107597947332655102 13369020357274323345 12358790888623824339 10701792841425208438 7095923207578276753 10482799876967936350 297544281087049869 15787505816972204440 10090154951515257537 12842493673770129519 3897311164491388095 17877571750190878058 7951360268125626686 6644552619565261927 3221837709360302325 7009487334502287076 4494434381712872710 8333537452534075113 5855564440942984643 6583044953881028556 1319788453362214656 10289681171118992893 11619011839272459322 2825353261944933828 2259478162213816564 11674032985670215710 10516345821997308194 1147990817404118963 17710632104125092997 16265801794445181519 4918360069975535540 11966889464535834495 15825830586842402773 12907839164815488112 13498347677486317961 3064425554808300253 10299056875051921488 14447312834034613675 14394525534907593038 9442307105462511692 9875551996175704135 3844571120240768893 180929968105560391 16200133137537218841 12906423071307555273 16001152726962684697 17243735470548529518 2972196922174846305 9189009279209558363 5267882657142043444 18322107969961945570 1264720810863255780 4744321755319178177 4015790535812156200 840761113332427833 4989190157989567634 5123754345132708760 1967655400392615123 17214003643419684047 4677283025761922890 1789238884249031268 8208596685919577468 2730475413631577658 18204035104224691839 13263804178346769923 14194724979799795240 17284066625567210321 8046189921977520550 9985620595978702301 13314077153629842553 4880578401566776382 6591976698950385975 16537090649770994842 12814007098970614989 8602754899413258593 1463405557686231063 13855813787317201312 828800093747913163 1837237110168656475 17117706299147410907 3843933051338610617 5106285476494769105 5137590805143090507 17394217533836408513 3719293522302027045 7344082289060408877 2464903015488922433 4967950439930248286 8156609239287341189 7808502731048141873 2349885432444268043 15624785557659728007 8954121084345129489 14130295927393629959 13944375694566237326 15077723121458907770 11803891175421394444 11971430716647266910 15755685559102425155 16812170130008874989 15817504644565671646 11954061547213012391 6829893479604254599 18079674495706402520 10154852930188393652 7275660376545208060 10279708661138797986 3518426762977574649 166461007891458625 10433104937014107107 11698563401487116425 8679581224130435770 5653437270518853181 11942536258494978201 4572320217818999498 12414009482754336916 8712117974942863427 12984918748783900142 5512817250829452661 9263222127848824059 989154031207260027 4935845358821069574 5229487637877574517 1759995573121666739 15399941761588079788 5144324292785640914 5506076277491172647 555642746264037846 918934594731060176 15495367306062395116 7393612193393875662 12547128449166825236 5942445027092845212 11509241169779952471 13542891897745684272 13208859191939235562 12817041440982751042 17090823071605996934 15092195094912048580 10529496448029868861 11298286508224505781 17607828835288719078 11327145919815109936 2246637926259238361 15969061793767792277 14451551183410490681 15995359269122821328 413903969010892884 5887169261823822608 15785579342431782507 17949152580980433824 10152008405810923249 14941141761057901268 5098795963950604134 18032334531006605738 7483813259430108939 2977470110755240741 14476545605296895133 2458934777469050284 1921418852265524097 7293205466238973412 6251531533764234882 123539194243874111 6506858418114460142 8370316776427239923 17737735620493135923 6972481948193371228 8623465993141058861 2073698569132884901 18166542418829676661 17737221159923173874 11722172693313824141 2205353234037235415 18296395098352179101 15552147311364470190 7085741453373948573 10498492331020695678 5926495058875161142 10861019831972310403 15037610450331256474 11734261170699412040 11853302507877637668 16199809069098402009 8111422744575550985 11638994544354905107 17435092517028862734 17413276612852714321 972607343689254156 4200481063178475462 897313989564946353 1900178320840551950 5460758618680712520 10512872258198881708 4638182085647148012 11957029909162044137 17363961328222459295 1103026756642922009 6143190745868589843 1680305058894056948 3414498169523333358 10714923850071270886 7744051579847488701 1826537556297117287 12340908874377418415 7239054554846609143 16475222789143515932 8864790820639725014 8980072053038124452 14174489706500927556 2526829994901958572 18375720596170532739 7092215579667690912 6961197485804096575 17846658992311113331 2864746758020747414 7271872872443268839 10801242410411756562 16031147476599240830 17174923283991470201 17025570737449720350 7098695878909985367 17546119181547181229 2864782043390618510 6705997361603867604 568559298875087228 8929528645316565824 13738238255225631586 9990525162225480481 3864379839060269415 14779307292783577934 10186328779188351556 18360225384932155888 14269417509280308733 2121842426139608979 7872017717384748064 14579967557426638500 9179737525918141769 3253003984468925297 14978298200552596696 14774811883749072647 3131108664264268558 2886577610499652862 10514347878096798077 16773754217380467256 6400276226791538445 2822483248247356633 6321483617507724681 17102642943934381447 6975074954075281458 14934448185948722347 4346199325518578395 9920639848198481503 8053641927999118759 15628761287848213039 5648358637580836377 9442613618970169257 1913490261726024972 14132559624279830871 2271041148782284810 1700466408587406297 10948649082131158152 17874405909411954845 16734152934885569463 17463227359744872165 9675027378307429744 5623381576440150184 16467065757515893113 6757306346868363753 6730642616422854385 4089186593943807458 9544279989584411076 9401369967130201516 196
next_genome_id: 10100
next_species_id: 21
threshold: 6
innovations:
  next_node: 16
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [0, 15, 26], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 13, 22], [4, 14, 24], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21], [13, 6, 23], [14, 5, 25], [15, 5, 27]]
  splits: [[0, 5, 15], [0, 6, 9], [1, 5, 10], [1, 6, 8], [2, 5, 11], [3, 5, 12], [3, 6, 7], [4, 5, 14], [4, 6, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5275029058264304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3840484031213967, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.549891687366796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13070224551681475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6374716735666064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233204190082059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0424885417824612, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0925167734443804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23899478042249425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1049038414506499, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4175713882262908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11374653822781669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.649270636079733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5908516381063054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48059671000467474, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2810765015302565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6096489258989344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3887523777344835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.216457860922437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11133948800903784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7629136789887976, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.002572236133209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6282683110912755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5329562464826337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7841404403318291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3056616687300327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.5884932938227685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3860212182924219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.334335181564132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9083038665724723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6851071666818527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2969280376812717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.424087020586867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0845289147296406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8362718598795886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0610636365210793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11244015531108209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23899478042249425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26556887427030257, enabled: true}
  - id: 10011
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
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2887359915663308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4871473542653813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5314890297214386, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2887359915663308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6374716735666064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8890975418269753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9361290978791241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29815509952154523, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.129867992967809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.200888996586004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03872121926267763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2837306539098967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7140950508603945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.916203185880852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7410560752589885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1200315648836434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9892750720368513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19425378446802333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.780501656858624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1510184926586198, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5349366484441287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33135149238614214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9999949808071855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4473375472887773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.914943465100563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.556108524295974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027577160381648147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5031824975018266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07914697401425586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8645458360524082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3683397715484455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2983216667213275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8430080293511568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6439799079789208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7413389960935977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.897351835856661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1070486592039503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2075888443594004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.039829175090423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0294640475952326, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22444222960814042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13579172507367698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.712866410652105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5594905809321142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6706684975183802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8991743865978923, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8457157534601694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8645458360524082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0633837275977576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2983216667213275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9890945412209396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9219566876106353, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.201245454925651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.481194221662111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0264804061077728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6036119273611722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4734761781896644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9984888961409368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23326182173163656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4692208938255562, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7207120219703684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8259709416723781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.13601092944994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37549037727024925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.167130682081223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2977875996681485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5645647010923149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0864227922754683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632559013578383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573344529167508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7894367443014498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.475278438845307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3187118236104212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -8, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0250485939722869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8954547453427515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3887523777344835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2492104374554474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2720155893085004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.002572236133209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5709503252514043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8362718598795886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.986737380088178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.553859969560596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5311266653760436, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1030643770707305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2051189505889046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1621924601632618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1049038414506499, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6824874761834936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24792927582423174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.516268747140761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8511673140778786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11743704294351165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5266827190102297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4871473542653813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8362718598795886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2158745371372859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0610636365210793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5079424886118039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.704832570197339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1181252702133153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3232819547319734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02267139065740853, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710754783665999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7889267229601398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9080357909749464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3144085856492354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5642076191959063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15354331097278387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6079171706138191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15225329378021824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23899478042249425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7585561828685117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28066556226346934, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6973575656608846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.372196657249906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4216413221228392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1474272933892669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09167655826775079, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6036119273611722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8061792145490692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8467455074480779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8880387284803968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.340379990242493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.510448063868552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3144085856492354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5213475288419669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.237889431492374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6920855647105462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5834152118010751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.030702684406947456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.531928282193583, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2570896002280001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4444635378597994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0223593768355879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3950765092855626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.216457860922437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0535198033184003, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8268131735666804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3453630436797531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4871473542653813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.017000717127656495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5506315846307994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.763827520459027, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.205689469695501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7218179977026808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09728519678812964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5101459642279116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.216457860922437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4370574919078917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9257007671965138, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46245136415695753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7712714439950558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0815714825308302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0761178284304207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.96884255258222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6246277650287473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23053318227542235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4316793748222596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.863149837938563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6564508620383488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6987476656877873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4843961697240826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.234806740418186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8645458360524082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.156562710812508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2698250086752152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11027321528418366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2345558356096354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5349366484441287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8815473904812638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.493070334628481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8238459052109919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27163103322590326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1906666948330653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1407625970527251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9635599712072693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19253139432361144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1619828867574078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4390231347812175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.364363429947205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.962173253283757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2946396278966922, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5447585502721635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29062892754571923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9346176131127033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5837861012327437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0610636365210793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14993751475959405, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9661095164311237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573344529167508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20308803998838165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0086018082932118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2946396278966922, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6982542542722876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4197298175494143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5512816677776957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9092527039621994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9361290978791241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24195595232881628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8032142420160142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1841463472897923, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6293650178642933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09966837843242449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.980050350997141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02850443376440545, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573344529167508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1619828867574078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2946396278966922, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3326476879024399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0829585813319174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4482371673528502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.242084446188485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9781261391430618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8681894810219004, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3050327739408889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1619828867574078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8938760732425153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -8, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19425378446802333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6342447221515652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2946396278966922, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5594905809321142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.239176536896902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6346027211431136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42840627164732326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7888277534763561, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.334335181564132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7712714439950558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2291855228300443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4896353279506329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6673334063754313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0207808638839895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3056616687300327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8645458360524082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07716064558484015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6885350332070546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.640647950287054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926990919558689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6036119273611722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4871473542653813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4473375472887773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3755773410473973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8880399273552967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2112905211514315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9239574569287119, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.032783734652027996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.928611778821625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6781703962870034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2396032941268874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0916066822390857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08992318233352406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4559026698802296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1049038414506499, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27163103322590326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29062892754571923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1843721182648057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8362718598795886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2368986270445055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42881049170617636, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3265049417362835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03887940914696926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7461894852093676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.287126722018649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5070977940423739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.121522775687959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.999321248535285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.883571447921937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.216457860922437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1880191726859775, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7712714439950558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0761178284304207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8704045344712936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.365577818786747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8645458360524082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8828231869583174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23899478042249425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2407613840441565, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.163579594249434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14914225894915956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.032783734652027996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3655411796963088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.446360449026428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3442552223424225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3674122562532207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.04239831266389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9828966063220774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9519506749657859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5785218917876831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7806336402948061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04083424075847497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27163103322590326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29062892754571923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8362718598795886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3170358781227463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0610636365210793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5311266653760436, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9785012337092773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6046988407867582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8937490296097723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7173836183282714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17004347482507826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.90873347392606, enabled: true}
  - id: 10075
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
      - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3684450116467888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.969295560703922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.449005660609643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.037295192357593265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5995217507793618, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.351047494235398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1062978729553885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3683397715484455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3144085856492354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3359251374332567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.032783734652027996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7173836183282714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.021262004178981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03872121926267763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3144085856492354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6046988407867582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4680602026197613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.097605236967963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.90873347392606, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5379446723194614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4473375472887773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6319824106897305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3144085856492354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6898318779013584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3655411796963088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5095428773347785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9843879349060594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027870539268287316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0712283891842157, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13140181457266653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6374716735666064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2361905371265933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5772003829097794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5314890297214386, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4871473542653813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9564840662947447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.868212279339327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.593547380593408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2982817687969246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3056616687300327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4093275762769033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9955634864061532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5092975478584189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3028079117069786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2405249051367537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.002572236133209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8433672812955186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.583506250923364, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27163103322590326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29062892754571923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6050227930327177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4654678437399693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8362718598795886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8623902420890626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0610636365210793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5311266653760436, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08508958047122361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19425378446802333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6980755389798246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5749011048226795, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2887359915663308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6374716735666064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8890975418269753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7341189838306919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3784918435258249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34725211505429465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17307843765570197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2276812921823435, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2130191322955971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4121018560393443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2548004622251407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4013380328521234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9194778381871374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3005029198708982, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.032783734652027996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5572918739261532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3144085856492354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9599156787074983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05913448863255999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6551416365125217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7652632362030318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7173836183282714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1002400991852075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03872121926267763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13410319746070598, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9312833339110806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27400375484057377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.002572236133209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.476886144532789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1921723894545357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7841404403318291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7671973333845608, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5641041958444353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6046988407867582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8645458360524082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.464917184090114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2983216667213275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941835023353038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1705073183511945, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8999595647778484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2983216667213275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2597677816727018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4625020212791155, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6036119273611722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29062892754571923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7323505944326871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.14971786407658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6450917129216032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1654782562298063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21047649265080937, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0558025724594677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08508958047122361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021935192728580133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4473375472887773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.594977017672081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0457150238924124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7318098992620471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1815040563003165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5749011048226795, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6236094250882223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7712714439950558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6697442254267678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3206996474424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6937192223250076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3682453239383875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2483187544552297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6466419728054564, enabled: true}
  - id: 10097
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
      - {innovation: 0, source: 0, target: 5, weight: -2.9312833339110806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3290063145355089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.041649418422675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3473823296702316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7173836183282714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7729049483325878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6918670243692576, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.980050350997141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29019376446578815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.793746235681189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7586720335033657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23899478042249425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780191235127368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1049038414506499, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5349366484441287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9217132102366734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6748339073331165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4473375472887773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1865540104429493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8728044802960182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6903484707647505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7722148010011727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08131828581945766, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 9
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9915
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0582170415635566, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3086563470153476, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0850352202805225, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.626436937577068, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.14671113640038347, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.045598886872433575, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.535659330383947, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0109509206856953, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5311266653760436, enabled: true}
  - id: 20
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10066]
    representative:
      id: 10066
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.3265049417362835, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.03887940914696926, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.477306819258806, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.011671466391711, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7461894852093676, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -7.287126722018649, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.46077422581071026, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.27510015839622, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2360909489087295, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.862491794414246, enabled: true}
champion:
  fitness: 10
  generation: 9
  genome:
    id: 982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
history:
  - [0, 0.33193518169248, 0.004066489783467193, 0.033734715142171565, 0, 51, 1, 6, 10, 0]
  - [1, 1.2148291877122939, 0.01909843489588085, 0.1294860252959659, 0, 121, 1, 6, 10, 0]
  - [2, 1.2148291877122939, 0.012317045797158253, 0.12086306242636435, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 6.331032400022574, 0.07777929238098129, 0.6401498656408949, 0, 374, 1, 6, 10, 0]
  - [4, 6.331032400022574, 0.08343737561870938, 0.655219487343195, 0, 400, 1, 6, 10, 0]
  - [5, 6.331032400022574, 0.11706375295957526, 0.7271837439279225, 0, 500, 1, 6, 10, 0]
  - [6, 6.331032400022574, 0.0640302592898661, 0.6298716721928707, 0, 600, 1, 6, 10, 0]
  - [7, 6.331032400022574, 0.1527942572220919, 0.8240972981525547, 0, 700, 2, 6, 10, 0]
  - [8, 6.331032400022574, 0.1363634614121109, 0.807421106458811, 0, 800, 1, 6, 10, 0]
  - [9, 10, 0.17594115559448775, 1.175996694286813, 0, 982, 1, 6, 10, 0]
  - [10, 10, 0.1211540269235218, 0.9980068415614434, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.24206344055241108, 1.3188797736691438, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 0.3442613057236926, 1.4099404123659953, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.31194738284338824, 1.2908508564761794, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.36436054690347547, 1.340435901055353, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 0.5602702261152254, 1.7993212036191217, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 0.44861746079644144, 1.514678936431998, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.32912771148922926, 1.1847523217035114, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 10, 0.42598378155247796, 1.4677889458124138, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.46380076248142743, 1.5056938746683894, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.6090390193561032, 1.927644057865461, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.6307744770164014, 1.8822524502267175, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.45539073633480315, 1.6925536069046814, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5488766038469928, 1.591235279671692, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 10, 0.5006641162106154, 1.5457241096856822, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 0.48742849308249553, 1.6723149729263018, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.5626906591221889, 2.0399613885411814, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.469904636213591, 1.6110934661480163, 0, 2700, 2, 6, 10.01, 0.01]
  - [28, 10, 0.30452668485525475, 1.1369192340010696, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.2052072286913945, 1.0778207433362712, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 0.3592553075154026, 1.5384341402005586, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.31525071212329836, 1.1978347562147051, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.5977362417843242, 1.7196097627810678, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.58229044198141, 1.5212073028393003, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.5762772687607419, 1.5326416855793632, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 0.3831544001919908, 1.3060625315344025, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.5750065318939706, 1.8882858464541736, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 10, 0.46868587864884176, 1.3370303417333835, 0, 3700, 1, 6, 10.09, 0.07]
  - [38, 10, 0.7181234885445739, 1.8616240226758862, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.5033505105795784, 1.7450896814516055, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.6437490390103049, 1.845338931914894, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.794927835779053, 1.8218623575149047, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.8031888966418171, 2.057525584292489, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.549591523653217, 1.6532636325393326, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.4116592411032105, 1.3921472613302448, 0, 4400, 1, 6, 10.01, 0.01]
  - [45, 10, 0.5599682232879162, 1.813912540861886, 0, 4500, 1, 6, 10.07, 0.07]
  - [46, 10, 0.7130254776383347, 1.8199981310630333, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.0244869304051647, 2.3408822393985567, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 0.8577869502481796, 2.090958720722075, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.437183363480708, 1.3381521578828801, 0, 4900, 1, 6, 10.01, 0.01]
  - [50, 10, 0.7539081367635141, 1.6216711574136076, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.4847941408326253, 1.5211907020446331, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.7371467630629153, 1.9437870068660457, 0, 5200, 2, 6, 10, 0]
  - [53, 10, 0.6510292710129151, 1.6966166303165071, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.6147078936905064, 1.5901681124754559, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.5528195055178561, 1.6568263203386326, 0, 5500, 3, 6, 10, 0]
  - [56, 10, 0.5905545018281128, 1.6427755010379443, 0, 5600, 2, 6, 10, 0]
  - [57, 10, 0.6763965496512163, 2.1233820197435125, 0, 5700, 1, 6, 10.01, 0.01]
  - [58, 10, 0.5143329751389824, 1.612391866260913, 0, 5800, 1, 6, 10.01, 0.01]
  - [59, 10, 0.6302358397821266, 1.8126870714849743, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 0.6442385784500807, 1.8478605050538144, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 0.920742022813474, 2.3722040187944735, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.6598216285117268, 1.960114322476664, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 0.46761343599902283, 1.4695046054118175, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 0.463322658826551, 1.5332333300163308, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 0.5942466795576677, 1.6303325768487118, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 0.710252750300959, 1.864030828191633, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 0.4688607217144328, 1.3836852631390109, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 0.3274752046653853, 1.1120179898666502, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 0.4034402170526446, 1.59778227482356, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 0.4753329916598576, 1.7947346059976368, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 0.7636025771060087, 2.235493808771535, 0, 7100, 1, 6, 10.01, 0.01]
  - [72, 10, 0.5764812928619106, 1.8291409860683485, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 0.5946970941458234, 1.719964112282299, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 0.5732409922607288, 1.6500925502981145, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 0.47014800228071435, 1.5451808485074496, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 0.7097341679689567, 1.787285730869846, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 0.858024622161752, 1.8477889608381257, 0, 7700, 2, 6, 10.01, 0.01]
  - [78, 10, 0.6210202299471503, 1.5466354794194557, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.5838202770292351, 1.4649975942997422, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 0.5642920626069934, 1.525974556833142, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 0.53304433851973, 1.4048894023342766, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.7278756674345069, 1.6478008196135758, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 0.6951394551060726, 1.6667881749879354, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 0.8109360633672548, 1.7527904892435606, 0, 8400, 1, 6, 10.01, 0.01]
  - [85, 10, 0.6457515819656672, 1.5166886761047726, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 0.8994693290358797, 1.728226921952196, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 0.8186995690466091, 1.8048292862914526, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 0.824068732180286, 1.8468895677454629, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 0.3786073726867027, 1.284743267340177, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 0.8822502099987101, 1.9664575587104363, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 0.6580273359643036, 1.539288922430711, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 0.6426645330503482, 1.679522514378403, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 0.8129308032615625, 1.7019080990544313, 0, 9300, 3, 6, 10, 0]
  - [94, 10, 1.2346022807330057, 2.61417718971594, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.6525987403491073, 1.7462197761644527, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 0.8043937452406373, 2.1985507488071887, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 0.7878455023270154, 2.0439547351931644, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 0.5323174750971161, 1.6496463109052761, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 0.7724128934166127, 2.112594848590387, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 9dcc251ff841f194
