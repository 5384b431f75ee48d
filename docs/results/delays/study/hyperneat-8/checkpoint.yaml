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

rng: 1889482191152909810 15949985860751130237 8503067993663422902 8903243414216505192 10280630077431069167 3768116845919978524 12580849358636564717 12083580096612180464 3069534816237930691 10608222291756727519 9931791175951153706 6378405509819579733 11882244991972047541 15360765701260530056 2381452246075285539 12419247847872448010 5890797706511882479 1748075982881276365 12639297771835167690 13028689249504447292 15430207805149447364 9054649860926503154 9479113377905613215 7946259229360861003 16783720305836184357 13498954227749705226 13770424105294421066 12517429754449752354 8348691653369643835 16483261831090767020 16834327599373756442 6492942377407525425 5777824525727719296 6681249433180136372 15943822230369770725 4092707699850880666 17805193373304599446 13077902736648660997 3688591940437243878 17392243264078245417 1261520780084799134 12707379958958816821 7403672010552528348 12436596618086078829 8934062797323512962 15123076008887556153 12488343165591522359 1663123742045109260 16709559675323331506 13446435138338984825 9227190835225965260 15879319096426799521 2851187714457858101 15418244176239413605 14428520850811809970 13764944464738463411 1962789296213336097 10627597724605861507 1338205864212856783 16475293851086563665 8861113202516835235 7535540125689483374 11484098607781671170 333081305826736900 12185242786800546502 17904374943219997737 3914334970457241279 17550934398407706770 5928839549542228872 7025119063327607640 3471105440581930377 13330239005909431542 12160034380508759745 1484465664141137078 14985089126918171319 10394332342133947492 411340346181211936 1669697462869328024 6785728820936391034 15296123278840854451 1042575429070763656 9186286270231652465 2201590962321005917 13294135951163216479 5829261547065846508 1397323475904462663 9983139046884576187 11480799420917003728 12144912873914989855 1816895238410464668 2624059294077183944 7209121578728408808 7952045386291343156 5293486329811956030 6867596191586802224 984917997336600954 17958894221937473995 2019782934777531546 1031955348143372835 4362857718044337516 9488575489547023078 16786999081308474586 11126000660043958200 1425173142028495617 4511232160085799356 7945374896407577949 12192748088093658977 8444701678764043564 14286156138719731205 5279291092040565463 18146050302808134515 17813749071696969701 3430031510786616448 1961517534444698269 3130287381163245291 17679440004414583311 13795826144090046383 11781190668601123182 17201434228420415295 11144115708139849830 17738670931673220052 5730378247165161699 3735590115849760940 3553500602282624280 6742409930912684087 8390032724284907248 3669037269347918064 4578334487677589466 18017694427881787692 6219149510163913241 9819926688158955195 15194900904689461574 458368831120101317 11545908879676404841 10069211838989932487 17215700780309068708 118802729700582597 10869167007556152461 3698797673004202391 2433058045826595854 11706792350899997796 6322568479660956387 18194220395003594162 7281224496176684495 8856566543456110272 16481548182870548735 2264691045087688632 11811083335140776567 5671397478061251150 1875807654623437216 12426667551373443275 13663504827857920984 15165395779617387463 17242215397281407370 17569835910772979027 344961108109663023 6435530058358683434 14692754983459560254 11624677128162528515 15832011865885792920 12327365935900859645 295929877125773616 17475044930485265746 14841522044453224466 18002948731180671379 3194444598019413401 14681863222113564779 16283843639482510224 8069612215921116603 17448953168101110298 14568342994044241396 15946559790252993585 4850548586416582539 11041963048910650401 10126486358505401983 17759574724679848194 5797769904417144306 17297123680503842032 3175706769529165781 16982902717012548200 5063754703747711978 15391816057331698519 5330477582320019019 3744552900692846714 3311757340743085279 8554138207071158010 12810419592297227879 14012286597944270774 14039365272181750430 6255244824691911433 2554188009989345614 10316450013979195065 6189353623291935155 16523536185961537623 6734068777627782998 437512179395381994 965936598347087927 8990097367124719568 5385518462387356332 251803197036379960 10397424963255480012 5871460876277861955 7463492965693606483 18110508266118848505 505415493229242920 7831086486213381378 15841679770070261380 15507832131419630820 8098113735189830935 12827168899623455685 368377032009147817 1269422705652676319 906671035922810764 6890482711082957949 17913098641752485973 2217221331786489377 16940440514375547943 12211578985131972123 15795241569877255142 1357683077304938911 12958666084780336392 16837388313079795503 13438322382029901816 13401072158008391024 16411575080726069395 12642690842681505186 15006848830651620179 5652237591783422578 12129169768709841373 14100815979214851086 15541682758136873247 14221288666764376558 774508308775050307 2006038989698991128 5050913611322797700 891744665384290577 16386970783131599994 734999118947587163 17182684643773474871 2623331319031348195 10127896464051531761 9128257107882928166 816387905832863040 7794957488933995409 5974065987283089304 15654660093528079503 5363736270397148735 14959216137719082290 1212888780278808176 9604271218874314777 17217172304131391479 18071051372637383013 12593804043215091856 5966042113832109472 16503651582365480115 12665266118417083077 8748704774701040393 6050549746346533924 2045868863289360838 2637214822677427571 11159129550719061510 17846772283236366994 2435400314918742927 10337409556783658886 9884546212997056863 430031170636941389 3212939446932876046 14378795874721870926 11015841740230536508 2805254723981351745 4489685738456220686 340638413637151468 14941557307550996767 18134104273642264585 3993264393713106970 5098542442321233970 1156860771631366476 6487019267100154622 792224005246844503 4252310293804797567 18276287982276305921 8249187422148766000 4198875750035619227 12571043601958912396 9892498347856164744 17182480855254196183 16380933050278801365 10056162323887095216 15690608996018247348 12286124254768546804 5883083232679035409 5309202015337834163 8610447768410579915 236758971145272222 6625349867391696185 6684567487664484112 18179195394339993480 2603446380528661854 17138153458973354872 11642757281020979007 14688721339912489614 10608510686554805943 8747974432643400300 5794771817093739031 2131693722192912857 2788773911661953707 12813800831025829714 9229323510401409749 8363510242840862869 6683519361613063276 15559412228933315376 2141944565190352342 2
next_genome_id: 10100
next_species_id: 16
threshold: 6
innovations:
  next_node: 15
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 11, 18], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 12, 20], [4, 14, 24], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23], [14, 6, 25]]
  splits: [[0, 5, 9], [1, 5, 8], [1, 6, 7], [2, 6, 10], [3, 5, 13], [3, 6, 11], [4, 5, 12], [4, 6, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9216453684303543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5126514847148226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23637466003306584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5292850965864933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5595912795713052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7635093798245483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.432999672754511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.228045354456985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7366613737826726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8813649562506191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3633529430509258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6802238018691267, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6862513182577529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3434961567708347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40002517234036494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08159425346908011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20572744294238396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4378626021089015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0268369643969657, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.005589106072657918, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.465736304555932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6757640453484182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1859416968319683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.042192206093431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2888107461072537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8389880744078504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19672999294547244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4653497785028504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12580466017463376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.844353085725843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5470368893122216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.449901127236533, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.432999672754511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.388308693243367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3633529430509258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5201918737182661, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9216453684303543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5248408547599253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0486988450326697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.04087481271266258, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6757640453484182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7700598801994925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4902036935578287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7930681698885086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685347390360209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8513231977492068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1533971323811592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.58627029021597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15582605529444932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0472192994596248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4756462994810732, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5837661644684913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.367526883603117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7381383487016135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8644945327698788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3330612345984797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08168025037324211, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46410308125432853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.259999218973256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6696164185000635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5470368893122216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0628589933064643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2018939009224696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3720213016419134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015806132760976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14784719923726453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0432371362946045, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.1402602235536032, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8054048562832146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9997620989065311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.079414815599608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5826027653802759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4406379676926573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4976426519864758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33408898804231835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5485887147085995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.267211383647865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2233088168022004, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.8237786268993927, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30284737749091645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008291152094669574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9646800222707346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.047514700951262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6469971293586986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.33296608931085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08168025037324211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4258289885472156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9759478005957412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766161583852115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45997373034501937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08819945839019824, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5657279851942623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6469971293586986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9905358754701372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5843753139969465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31569697334195057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4277626025345448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8401774894090919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0260857702991903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7130907189718458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.237979280684233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.940547956565828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4787949230764883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7095650952705455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4258289885472156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9759478005957412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.263941918106415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07558172196834223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6757640453484182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4512517504881388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.042192206093431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5511181285879494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19672999294547244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24911471734392787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8927023664945074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8287878336136771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2776694475919546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.013714473519701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6204893749941043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44850028680082965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5201211545869102, enabled: true}
  - id: 10025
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9571129124718396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3616828742879664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015806132760976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8502056766481232, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.188091502127193, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0894538235146185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5111837234884125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.094931492313861, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2796876089969866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9829263718146164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2674712131261523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7130907189718458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0077922770972791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.940547956565828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7622131319458617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6081580710406896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0995775207259535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2651287900402499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5657279851942623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7035317428196395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07695276359825726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1503268091973253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3616828742879664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9266521868671421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9529291391299415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3485242679438314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954360434024003, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.02739587634185, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7061676385162325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1463815113860063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5126514847148226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5292850965864933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3946736437502633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449901127236533, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3787712014710982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3408117018947672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8650748308091905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15690945815708174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5880925437688851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015806132760976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5470368893122216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0432371362946045, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.811663342557811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6728571468342611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03779075476307958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7288350871213867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.33296608931085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23397866123427957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202955109083172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1042055718224226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6096391405727941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.101890809080734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1463815113860063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1285212482210976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7227307235923386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5243473195249391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5292850965864933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03225215379089075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.276123611224186, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5057533999690604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2589003054894834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11379509027773249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3821127341643651, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.033169319119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6757640453484182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8197971303703425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2646848012340224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1116764616163386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19672999294547244, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8013329408984695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7667240091186103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9216453684303543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.300958813755381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8551298781352688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0894538235146185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4976426519864758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5248408547599253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021349952977283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7486887428113644, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5371220047791365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6757640453484182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6442579078002513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766161583852115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.042192206093431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34435156538470285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08369121588715767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.665811568749648, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5595912795713052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.452354508394299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28339133561944485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.228045354456985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.388308693243367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7932261268897792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8938199215611968, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4653497785028504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4976426519864758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.534633307762984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.73195818072977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3024114202255253, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.147175373933192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1342561484519165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03779075476307958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6469971293586986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.212232451412155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8550331853772905, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.22606095601014276, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2019092352552048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.240668390057285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9529291391299415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.891831432591255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954360434024003, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5595912795713052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9569743024727605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4976426519864758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.417991827361832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.388308693243367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3633529430509258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4048127752131234, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42938260046809706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2289219923687642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.033131904445293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015806132760976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7191878856178415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0432371362946045, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08207343313158122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1250434673002505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7198213424793938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.404515268105048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3923768783161766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678603528258261, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5595912795713052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.452354508394299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.432999672754511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8495450904783091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.388308693243367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3633529430509258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15947267598568426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5835296588102614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.278436116418621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8086854572639876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6594103155609934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7602682345836076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2768915265105694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.472126629878285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9352453347926075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.635702658455602, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.003680057528659, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.330154535807038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2651287900402499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12982138918249014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9398824517176396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0432371362946045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.539935566375951, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0716082857026157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7837247127983704, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.676195356699957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.228087908085858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.321114014686607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.472126629878285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1866441347515815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954360434024003, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0042068245185347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241386200575639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34762336246072356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9529291391299415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954360434024003, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9216453684303543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2094007008494627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5177395572936427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27019576475364654, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.8967608946433135, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2651287900402499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6287404391232313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5519584013992659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.276123611224186, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4986004690907427, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.633146821008729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241386200575639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.112134790037569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6356178041625747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5903300467448083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954360434024003, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.7005753486570991, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7061676385162325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5111837234884125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7271693834664674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5248408547599253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5111147604920414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1403063811485978, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6042499079714876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1463815113860063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4615072446793227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20554595701412204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5292850965864933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45231180213785405, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3616828742879664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.228045354456985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015806132760976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2871094802056058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18990373427170404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7637780425074614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0142639034403014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8456691122008111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7894180282124061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.002228081809319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5625560566457651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5126514847148226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5248408547599253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9829263718146164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8416914772891806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.17533282392169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9829263718146164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.5543405486358777, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3652510215396687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.918417678192698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8207536257488184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6211395202534286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.15183340113603, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.293852213645412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10609981433071991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.817087106302324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8654531811031876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.005589106072657918, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9014607502987178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7700598801994925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09562939802118789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.954360434024003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7061676385162325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9193412023113225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43306959929285216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.940547956565828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23637466003306584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7718546253794181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1321171494469895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2870077555429652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6442579078002513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.228045354456985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.388308693243367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3426189444752278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.980960358111488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9510070786743042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22606095601014276, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5808690938888614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.815478977738416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6757640453484182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211425155136445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7809893957297374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23143276677836622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8132592969929686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4761429532014619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1193465493521606, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32129187215309263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.452354508394299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.432999672754511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.715414806576867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09575321013240212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3633529430509258, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7130907189718458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7212297880027223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5465902561515266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.744915078797908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766161583852115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.278436116418621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.22606095601014276, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5836683612535906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0894538235146185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41644199538155235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4976426519864758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2912299316516036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.162213882307295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2810827577484586, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4258289885472156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9739328323567373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3434961567708347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3121325816226309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4786894523603821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.63081264806147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08159425346908011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449901127236533, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0894538235146185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24886630360527995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878233642445098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6519459435009431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04421694461890402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08168025037324211, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 2.43381799784929, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02494947107694956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1782980803318273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2412578788305355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25135807686326295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21069603479286353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5261587129997687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783228382094444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4412757263785518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9941830917001984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1321171494469895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4825531656184752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766161583852115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26627784753970557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44279665336827845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5111837234884125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8954605200718876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.733004356855348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5248408547599253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0515901105740556, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.932169535363156, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3072177441125112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7130907189718458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.581525040142158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7273789658449665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.523358924287478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.676195356699957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1321171494469895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7184334925323935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8507144587914548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.844345216091107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0471042884867572, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2651287900402499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5657279851942623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.207327721306025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.875360303265299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15345804785755235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0652440510558068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3094890879519785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.276123611224186, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.343967566628154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2955438155315389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3669677387944317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12047285867452363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7458183575536379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.276123611224186, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0802931278533674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1124291555697072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.012549043298459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3169118746698124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41376541283018364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06889282107217018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1321171494469895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4976426519864758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4766161583852115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.706419633662872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724115625902814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9095824166858129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5032137701439443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.123714922729107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.513970767469034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8246057524785473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5595912795713052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.432999672754511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1782980803318273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9856993148521521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3318206040223144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18067015500316702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9248051951934516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3633529430509258, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.252013078577752, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801299257384958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0256484195031097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.278436116418621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3619794003551164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.7898958875098221, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7003165785633421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12580143498916696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0398279273729622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10091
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
      - {innovation: 0, source: 0, target: 5, weight: 1.0774399486539585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8092361685700797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3885924737701316, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08583203639713965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6442579078002513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.560333334196712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4258289885472156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5547894535638329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3616828742879664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.357572980165905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5015806132760976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47976353058340643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8062862021235135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08159425346908011, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.0510557386703148, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285689485395392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.102673599236561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8114577214403212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2603588753039563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.742797405063912, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5288698586858605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15768057101142724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6442579078002513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.968517207810312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6012688716869358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5771252619346696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08168025037324211, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.22606095601014276, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8752459189448233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8305733625191095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9216453684303543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5965288636365775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7585078704748642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9529291391299415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4647006471377628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5772042947766205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3212022215311034, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.0010019781234663627, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3979745571873834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49573724375363293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6358330920711828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.219185620412018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5410507422728053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5441874619104347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8654531811031876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.77230395380881, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142980224319881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1693275233735303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5111837234884125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9549807554049984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5041247072078625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5248408547599253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4012751664939921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777759799114239, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -0.005589106072657918, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7223547342432677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0894538235146185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5111837234884125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6248714454959184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27432129985127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5864353411262466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4818711341472138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.816116394892712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1331297436908277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
species:
  - id: 0
    best_fitness: 3.508175573600449
    last_improved: 62
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9924
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8467297794366344, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.20636515337518924, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8842588899250835, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.004051963731652786, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1384975498666219, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.4034691266867116, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.566755904647266, enabled: false}
        - {innovation: 9, source: 4, target: 6, weight: 1.2571369535719719, enabled: true}
champion:
  fitness: 3.508175573600449
  generation: 62
  genome:
    id: 6274
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
history:
  - [0, 3.0477401937058114e-67, 3.0477401937058116e-69, 3.03246320430217e-68, 0, 29, 1, 6, 10, 0]
  - [1, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839706007e-37, 0, 165, 1, 6, 10, 0]
  - [2, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 200, 1, 6, 10, 0]
  - [3, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 300, 1, 6, 10, 0]
  - [4, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 400, 1, 6, 10, 0]
  - [5, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 500, 1, 6, 10, 0]
  - [6, 9.082650195047267e-36, 9.092860563508368e-38, 9.037025931408065e-37, 0, 600, 1, 6, 10, 0]
  - [7, 9.082650195047267e-36, 9.082650195047267e-38, 9.037122839705978e-37, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 5.531715509049604e-05, 5.531715516265813e-07, 5.503987437079679e-06, 0, 880, 1, 6, 10, 0]
  - [9, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 900, 1, 6, 10, 0]
  - [10, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1000, 1, 6, 10, 0]
  - [11, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1100, 1, 6, 10, 0]
  - [12, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1200, 1, 6, 10, 0]
  - [13, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1300, 1, 6, 10, 0]
  - [14, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1400, 1, 6, 10, 0]
  - [15, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1500, 1, 6, 10, 0]
  - [16, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1600, 1, 6, 10, 0]
  - [17, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 1700, 1, 6, 10, 0]
  - [18, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 1800, 2, 6, 10, 0]
  - [19, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 1900, 1, 6, 10.01, 0.01]
  - [20, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2000, 1, 6, 10.03, 0.05]
  - [21, 5.531715509049604e-05, 5.531715509049798e-07, 5.503987437152203e-06, 0, 2100, 1, 6, 9.91, 0.02]
  - [22, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2200, 2, 6, 9.86, 0]
  - [23, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2300, 1, 6, 9.68, 0.01]
  - [24, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2400, 1, 6, 9.76, 0]
  - [25, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2500, 1, 6, 9.67, 0]
  - [26, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2600, 2, 6, 9.61, 0]
  - [27, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 2700, 3, 6, 9.81, 0]
  - [28, 5.531715509049604e-05, 5.531716794386829e-07, 5.503987424234218e-06, 0, 2800, 1, 6, 9.73, 0]
  - [29, 5.531715509049604e-05, 5.534865335857162e-07, 5.503956672395593e-06, 0, 2900, 1, 6, 9.8, 0]
  - [30, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3000, 2, 6, 9.67, 0]
  - [31, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3100, 1, 6, 9.57, 0]
  - [32, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3200, 1, 6, 9.57, 0]
  - [33, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3300, 1, 6, 9.58, 0]
  - [34, 5.531715509049604e-05, 1.106343101809921e-06, 7.744401712669445e-06, 0, 3400, 2, 6, 9.69, 0]
  - [35, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3500, 1, 6, 9.61, 0]
  - [36, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3600, 2, 6, 9.45, 0]
  - [37, 5.531715509049604e-05, 5.531715509526135e-07, 5.5039874371474e-06, 0, 3700, 3, 6, 9.33, 0]
  - [38, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3800, 2, 6, 9.35, 0]
  - [39, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 3900, 1, 6, 9.38, 0]
  - [40, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4000, 1, 6, 9.38, 0]
  - [41, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4100, 1, 6, 9.37, 0]
  - [42, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4200, 2, 6, 9.36, 0]
  - [43, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4300, 3, 6, 9.35, 0]
  - [44, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4400, 1, 6, 9.44, 0]
  - [45, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4500, 1, 6, 9.31, 0]
  - [46, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4600, 1, 6, 9.4, 0]
  - [47, 5.531715509049604e-05, 5.531715509049649e-07, 5.503987437152206e-06, 0, 4700, 1, 6, 9.39, 0]
  - [48, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4800, 1, 6, 9.52, 0.01]
  - [49, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 4900, 1, 6, 9.51, 0]
  - [50, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5000, 1, 6, 9.52, 0]
  - [51, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5100, 2, 6, 9.53, 0]
  - [52, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5200, 1, 6, 9.44, 0]
  - [53, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5300, 1, 6, 9.52, 0]
  - [54, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5400, 1, 6, 9.45, 0]
  - [55, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5500, 1, 6, 9.47, 0]
  - [56, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5600, 2, 6, 9.49, 0]
  - [57, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5700, 3, 6, 9.5, 0]
  - [58, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5800, 4, 6, 9.37, 0]
  - [59, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 5900, 2, 6, 9.31, 0]
  - [60, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 6000, 3, 6, 9.49, 0]
  - [61, 5.531715509049604e-05, 5.531715509049605e-07, 5.503987437152207e-06, 0, 6100, 1, 6, 9.54, 0.01]
  - [62, 3.508175573600449, 0.03508230890755539, 0.34905900673723217, 0, 6274, 1, 6, 9.65, 0]
  - [63, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6300, 1, 6, 9.79, 0]
  - [64, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6400, 1, 6, 10, 0]
  - [65, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6500, 1, 6, 10, 0]
  - [66, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6600, 1, 6, 10, 0]
  - [67, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6700, 1, 6, 10, 0]
  - [68, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 6800, 1, 6, 10, 0]
  - [69, 3.508175573600449, 0.07016351147200899, 0.4911445803040621, 0, 6900, 1, 6, 10, 0]
  - [70, 3.508175573600449, 0.06873170859694014, 0.4812284733260619, 0, 7000, 1, 6, 10, 0]
  - [71, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7100, 1, 6, 10, 0]
  - [72, 3.508175573600449, 0.03508175573604869, 0.34905906228967165, 0, 7200, 1, 6, 10, 0]
  - [73, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7300, 1, 6, 10, 0]
  - [74, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7400, 1, 6, 10, 0]
  - [75, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7500, 1, 6, 10, 0]
  - [76, 3.508175573600449, 0.035081756498190876, 0.3490590622130723, 0, 7600, 1, 6, 10, 0]
  - [77, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7700, 1, 6, 10.01, 0.01]
  - [78, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7800, 1, 6, 10, 0]
  - [79, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 3.508175573600449, 0.03568738508250046, 0.3490502081199424, 0, 8000, 1, 6, 10, 0]
  - [81, 3.508175573600449, 0.03508175573600451, 0.3490590622896755, 0, 8100, 1, 6, 10, 0]
  - [82, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8200, 1, 6, 10, 0]
  - [83, 3.508175573600449, 0.03508175573613302, 0.3490590622896623, 0, 8300, 1, 6, 10, 0]
  - [84, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8400, 1, 6, 10, 0]
  - [85, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8500, 1, 6, 10, 0]
  - [86, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 8600, 1, 6, 10, 0]
  - [87, 3.508175573600449, 0.03508175573634094, 0.3490590622896409, 0, 8700, 1, 6, 10, 0]
  - [88, 3.508175573600449, 0.035516915623453514, 0.34904218035852047, 0, 8800, 1, 6, 10.01, 0.01]
  - [89, 3.508175573600449, 0.035081765498354636, 0.34905906130853664, 0, 8900, 1, 6, 10.01, 0.01]
  - [90, 3.508175573600449, 0.03508175573604869, 0.34905906228967165, 0, 9000, 1, 6, 10.02, 0.05]
  - [91, 3.508175573600449, 0.03508682732654704, 0.34905855622277643, 0, 9100, 1, 6, 10.03, 0.07]
  - [92, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9200, 1, 6, 10.06, 0.1]
  - [93, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9300, 1, 6, 10.04, 0.15]
  - [94, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9400, 1, 6, 9.96, 0.05]
  - [95, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9500, 1, 6, 9.92, 0.04]
  - [96, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9600, 1, 6, 9.72, 0]
  - [97, 3.508175573600449, 0.03508175573600449, 0.3490590622896755, 0, 9700, 1, 6, 9.74, 0]
  - [98, 3.508175573600449, 0.03508426117637629, 0.3490588113702442, 0, 9800, 1, 6, 9.67, 0]
  - [99, 3.508175573600449, 0.03527265112233159, 0.3490450439982246, 0, 9900, 1, 6, 9.72, 0]
# checksum fnv1a64 3f11a8a4a2f66ba0
