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

rng: 14030368353471578099 13215094354151865576 5679754998125228753 9147211901301596172 12079314255100207772 2052298323656493711 7052150488801941314 4710880052421886723 8675171304219181794 7469728919660841610 4793479131215501036 16066994243951738956 2944860902091528814 5277955672322679845 15084987018745204599 11169769732814694757 11482009536896219753 10597208631240518951 17522603457986171637 9231848094109923835 15016187534302084028 2364378497856534522 1819944916967944012 17680071506966599823 11256282285385313097 18105419179137421303 3589973307320235562 7943136850687526379 6382054953342365116 585167879186497304 18344531661309604887 1491366665738696093 1521538457293813501 14433656409483345943 16579013011296028985 3038934389796071871 2604768517259561442 15472918076082785773 16360814113081339813 8278159060979853265 8239540158971191950 7764798131492530028 12961614037525179222 15884210482484948504 3064547886922198562 11989203954133633917 2072306805691418322 18160935806829394355 12622822018365465212 17915386629186340822 7932569198551149040 7833509218693167408 11634349088317069548 17092199129888931383 5383223218398888386 15121089204421785213 13782766842180442356 3610992365685831233 14691686743294739756 18359174925992884324 5785209664861911992 5701383543736112202 14809618385869173962 14598338859830991081 17257618208644508127 14733187737000183453 9513636329809926010 16556143624776747109 16483432697452337237 16641458514388746379 5458413698828129832 15133776184352363269 16427352869657642583 9691021297544319501 1171331324641151402 7237422113162709380 17378229325187067666 10090081062327195915 13882703307777805437 1543893149575545339 14358464308189262499 15232932206599668904 2519646623080581658 10083786749263813703 3988610397318992371 1351215407146839308 14117348323747570948 6338318813600519300 1371059791905134834 13953483195765417307 9318882341824805274 15858723477321846023 10318673396954191337 7334618555552585772 16467766494275040710 4492014697484674734 10258508038441279228 15777311214406023227 10991506881833917420 13434356300645362161 15640255074289696207 770611985112788219 10706072586981591257 11488946208819164724 3932091461800497617 12065987715374099335 731308900147995788 15118220164155526411 1564576474567402262 16820814797371537316 10048879756847033937 15859244249481841217 14129070354374897611 12377101884989015012 4228558924948368288 15206130442062836188 9307181158135983042 8758471250525258368 13033489976963141476 8496569609470103274 4986426565799155505 10924804204498089559 15816183937374243208 6189395517808926309 5228055283534764873 15897267718896822644 14172124115894611090 4879635080020364459 6752477035649168145 5559937476402176766 5081173718214338287 6094871417533432355 11040235042323341658 15457886773850942622 1196240428478315083 1118086573727528218 548647528230163877 14796428931556224006 17734270596175383416 2892714741935150147 5468426637548131333 10867507934562741615 27259437229347540 11102717249021723089 2366315254003687229 17831208949765437378 10518299922779347606 11088777277857857491 660812510373213588 11317558612096766806 828014883678996529 17651179706151967892 5875162686676919307 2365369408641574577 6830922421726270041 6483677610415356311 17360131390278161571 2165318857704644104 16396322922323310511 1556653493716416920 1601326902855038826 16095379572249171891 7153028082980619585 12752195349557562562 939608551410180587 4112553504161700564 10051973860126289018 2323061365223148133 1037560537036444557 1798877548166869925 15622040465633660971 284417804383570859 9151111369256371666 16114864570649486966 10339156918562435969 18193822068132811395 5472310390733785529 14288048741144031845 13148262447795511479 7515952506355488347 16563948496903035931 10122928244428735995 4127205386788013169 8352044717025587671 12363379143973968029 10891035958903180906 2981945396043374601 6617371396754670332 6338425302049885085 2313395295423075852 10326181022597045327 12300244436233141400 5963093040267585909 2357912674440030159 13117868544526456399 17365345916943287288 885967785729539334 13456734179690755257 5548128335409820472 14819828374441678264 4369073937574353279 17352966508574257261 3426966324540900605 7238607781369456253 13754674596219065620 2071822993734338040 17137574475362035149 2531777382351688247 1378453671667431341 10088833131735652403 2994604046607975440 13063298229568349035 11900483239469891650 10442939806421083656 10435488277421763441 12492261845531479687 17144761852187898611 9971787594590197926 12332217882967461160 8154077633922000422 3619398925406177069 1174949321798271234 4469019331131736709 1465497715070338885 3444562341778561673 11850743642643476888 3309815086441385398 10318094655177617534 6616319905233588808 12790486266207539984 977927107225473793 5192416432588382518 3571851472784518171 11756926127784041346 3967924373226123163 11514774736463212442 13086705174811089869 7319143042752938592 15437939318027691735 11916261885980743596 15859609128642263805 7078221011297691622 11067715328442683386 6591169113489500613 9606566220110853003 4858870323966937099 8102406803147553674 13138783368463241944 1820770755205106498 3638537703821922858 9046927301641679207 7094819008606634107 16917656767694768172 16697380764121588526 15631307458021204745 6362645990060855709 889264489201385241 18318900167267293357 12779303994846189294 9868892295625288285 17023568692982717248 6362468900021733156 17741197666233110279 18096423819293733130 16873122141072600853 12427454190544935527 16312960055321294816 8793682838561811332 13977825360270667497 12729186260440046660 3781482858671284317 12931774233262215257 3245891456637482408 5054830308699546809 15984714642107360173 12689893279263949349 434594431163353763 3679224576274968419 17554250775078984406 5476060726414671762 15143796482371960737 13555966041315978937 10601434151564906941 9175315634809426193 14074775296045549310 242718459741428046 2559185508322719173 10295459440986098455 14033349701757143777 16774977146362634610 8639350199196435970 1180410636598936686 13896190925261394445 10108339090645172673 682623320758758998 6896928565390065940 2919872257747620738 8527010402911944208 5350294631678698228 13208597215514467096 9666225598675913185 4882850848923925223 16095967875309299914 10753026654084380628 16804104030533969227 11003986676786988676 16460541892072638814 10702065038612225260 6862029617814884124 16881385321896858959 8398106333566440967 15126179032209883015 175
next_genome_id: 10100
next_species_id: 23
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 9, 14], [7, 5, 11], [8, 5, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19]]
  splits: [[1, 5, 8], [1, 6, 11], [2, 5, 7], [3, 5, 10], [4, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0691012565607458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.055784868944475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7997415166181864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0604564951044062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7560041825841115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.41507319929792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1432264077166383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.544077531724754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02910515418417725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3216312845696041, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3488064629667085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27928273501053025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5396368429460368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3380392072680487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4908728886485694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.089809376325767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7164299957247837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4613892566058637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9706669149560025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.993599176091667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48350346748441353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3314339121520677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.233676918892099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.011626953585674227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0912469839576175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43812633060315354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43964017584862425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3059664800402255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.303040351557519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7869459449434157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1324779479751272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23516974248419248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9378198460999632, enabled: true}
  - id: 10007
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
      - {innovation: 0, source: 0, target: 5, weight: 2.3315865829378644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0604564951044062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24171805590796303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1298212912445934, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4708410431450514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.576949201809056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9149036349986618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07752279896814596, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.09925903975802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7390894010103957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7358259014329073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.161685972214372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02910515418417725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4614249809771125, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0320724933320462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8773168425779249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.29565072996435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3664025797718636, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4078075895431392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3897611068377108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1903267700542518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.792117054672049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5363670758660402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4028282863110904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.043729456433014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03529405831321397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8760624335028236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6589968814157925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.779825163311579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0604564951044062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.038230034461721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7084612030849937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8105395003072933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5788642616662079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.015845017026921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6630772062722132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3227802590001736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18994816041325258, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.231277187287446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5033152319012315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.213358898134104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47356964796224094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5185828179197953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0693223080263918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0800025702758926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7531735167375638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.83330063729789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.910170511838965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1661552541597247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.69198483614572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02910515418417725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1067320066558477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0805821856421467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33091457188641527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9596422293655449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.01593076321747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45513839332166994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6498005858153273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3216312845696041, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6516374143622675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0604564951044062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.047939441462841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5614826962621393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.538970159817968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37465876229528877, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9284469042751975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19006817743846183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6883171045166601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0097785732759443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7496446634505494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20601684539598453, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9174315587724158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4718313382351069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.493142498955204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.837674383985216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10452281225572779, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.048892744686480194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.015845017026921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4708410431450514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7572756327133878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777456170340383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5348363061314227, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8607315868672669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2607922908145004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3095989000459395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4149128376839939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3614931126373426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.183661836187182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.134090582166838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.856868273316227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.819867133309591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7825398275972619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.812783246276101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1943654665519312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04112568776280545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19052626074596146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07752279896814596, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.189706326240806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.474421134714691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1616427293761233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.045160288413843175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.1701402617582115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.427170650634681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.484605390651313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.67989454118743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24171805590796303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5797717390199186, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7451445405468244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40428542718581184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2454567612050285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.624633753201932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.617084772664351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7087912931984376, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20050858438642294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.87423933118679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014356999016250982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5641419766976127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.239726296161408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9843206055944453, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6781908098687948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4420860254643758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1637088626584216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.053889342933509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.176917233476941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1943654665519312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6223968291230582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43116636867250857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.576949201809056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8921410759816886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07892809345565477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07752279896814596, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0172366335649783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8101704486163829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6415819231552473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.425035715298458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.134090582166838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9800922609434989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.313887479934182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8806796143508171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6532495504134931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.183661836187182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3216312845696041, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6702999866096264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6779560127104856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.089809376325767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9117001418557027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.133690890761002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0604564951044062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17746067431599255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6970547225547978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0679154881687536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.837674383985216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08127680561592698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5304616653531486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0650135959336504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1432264077166383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3057515084769726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.465573390573269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02910515418417725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5643646035651209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6498005858153273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5744797505752435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.478043266578736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8677321911039189, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.910170511838965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3885659412077371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.914626632404264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3370913643335303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8921410759816886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38075830809024785, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20712227009840767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.891523403073355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6298244504174075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5510945664775437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1183428605369246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5230167311558187, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6648415636296944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.910170511838965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.321786008404526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4495568634678184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.247342022460407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3629473993424255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20402832376237023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25007234220149055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.330999916333326, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7721443139596218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.247034791383022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9596422293655449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9663854932742475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2380044467053759, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5643646035651209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.20805022419653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.73850021319107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.493142498955204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.379614223438196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6312909087941039, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2695963264810988, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32453696297098644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8624418380499406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1432264077166383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.033132045114260045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3954252432351472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42007360476878164, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2022960486752732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21227713338697315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9596422293655449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31278010032170345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777456170340383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4060558262137952, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.252144123205991, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.011626953585674227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7825398275972619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5641419766976127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02062514374269564, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2163108956447086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7825398275972619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.833875410721988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02910515418417725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2066982603840912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8428114773975677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27928273501053025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5396368429460368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7557792105320291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014356999016250982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3010686636508604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3691803437462196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.015845017026921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7338554672973645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1426859886463551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7943513683444756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8921410759816886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36103491629516715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2252267567960522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.344032467120646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3444977384985888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4274476185850387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4324390974290049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.619022944748833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5738659477355768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0784439788681555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3254995672426955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.494694601678044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2677331392022595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.210333182978864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1903965076567986, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8327703786578016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8386005157957612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2322714210011264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9432381410786577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4272970205721505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5790148656468785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7031623996494436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7825398275972619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7459055269083938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.955571684755366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4078075895431392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27928273501053025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8864662794517848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6575199750358887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3145748612892605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33577931493069624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8401514389552502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2625043197082866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31894600509950566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6992667672485031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.496618700108746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.003870814061542549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6726835273085567, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.072866009067445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5544577023179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3314339121520677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.645415164545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8613883484950894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6465945551481848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1723646502165312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4012892222585939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9234265606585199, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4078075895431392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3488064629667085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27928273501053025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9225843554425825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02230067839396832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.043729456433014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07988769367737092, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6458813456694925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3817111128112214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9123916144989699, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3764758217799191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8921410759816886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6206432250284368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1560066365401263, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4078075895431392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5396368429460368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8112588269083096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6607687311914818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2089314097331225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.392341899122806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03557717626499779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16736513727955518, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.586437901562498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9596422293655449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.655745401552329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21618163869107898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41732132122505183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4673623779310425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4420860254643758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3314339121520677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.089809376325767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5907186420297766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49862900743806604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3488064629667085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1388734291669094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5396368429460368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.043729456433014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.225322921410521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3314339121520677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4097101820023243, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1943654665519312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.647955907079283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.015845017026921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0604564951044062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.665789996841393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8067215887113172, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3838488430081107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5304616653531486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27928273501053025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5396368429460368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4028282863110904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4050026275214366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.379733650577877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.32019339968043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7907334900187026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7825398275972619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9743985498035157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1172333101614418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.481921590703807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.888017342073371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2525583512634839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0755159681810611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.043729456433014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.663342275757548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33108687026945627, enabled: true}
  - id: 10074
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
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8313976632857599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.622895480785396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.705337292726277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3792638877363017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42601015246742646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10546020123903614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35101534371915855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.911431284943952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1447281338751634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13471312889947168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7722551316558784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5069226575191483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9495613827995192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5025416387859588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.043729456433014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.837674383985216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04397843578056354, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6680629488493227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20050858438642294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3550844987301283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.393233533865341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5641419766976127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.571810409693571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1229146915583414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4230650393748707, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.576906775339267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.01095592399261, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.833597276376996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.91548806368442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.494767447861086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6387885320959339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.646503033330388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6770854828009039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3314339121520677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.183661836187182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.134090582166838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17569725217347687, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6498005858153273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3095989000459395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8161736134121242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23684822663579233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4149128376839939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.089809376325767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.253221118568126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06535212423552106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8891976713673664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.895178051010961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4708410431450514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004827016923760835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.576949201809056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.613497025795454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777456170340383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09123058699869957, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3011082277659052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4673623779310425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6914577677713383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4420860254643758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.329010317626452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7305219765196735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.761569445695831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4146559978486782, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6453251335603654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0222986686072226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0497674534881458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062818100324716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014356999016250982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5641419766976127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.496618700108746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1493452891568652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5764118532116888, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0398658615238894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.026505386846318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7795998186220157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0121418551445256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.938259582777121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5183995593749946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.665740450000518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.055399204783743605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8433006878231702, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0074905111868226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6498005858153273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27928273501053025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2548507408173917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1825117297723906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4149128376839939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.043729456433014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.183661836187182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648853661428555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08932753870431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7232040687602832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848825315003865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6671825398856069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32655022848094517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994959142887011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.816614084138596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13662727235614353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8466687553978891, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6467495336751568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1998836513004438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8848486530406863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0277586931260356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.976337998857989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.757765458857703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.023521276413885683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2050805771174285, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18404024017273446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7825947849492478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6262739824248382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6281257973426746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9996559896287234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2031926283519454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0220756297502398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6742017908692124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5087331107907729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0392280110774155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3336919470945499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8734164183569968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2202580964870675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6488538885902244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.194299624712745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4339455920936545, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49061010527514404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9132076028593271, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8668495138994812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4271473683096014, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4723270682895754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6310766536257698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5070111535760797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6849738421353062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.403871349204419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.177362981360155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.558335326822042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0120046242991823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1191278609725857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7722194098271432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7610768297227626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5605124260564041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3781807812812459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.102272339751301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1499177569434735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7917267629021982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2944652355604678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31674058384950093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2780491488549472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.261413793468886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1359058154815076, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.8301202905122185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.394045954768285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019878302378317253, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 6, weight: -1.1359058154815076, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10012, 10013, 10014, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9971
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4637983555807028, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4452903745943468, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8887006823822305, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8832112718296004, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6243284428464246, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7539608498542207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8623659089850201, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -5.891400518292194, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2181080206231494, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.37101520960080475, enabled: true}
  - id: 22
    best_fitness: 3.9867868580659187
    last_improved: 99
    created: 99
    members: [10011, 10015]
    representative:
      id: 9906
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0949905363362109, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7089082172133705, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.757442029913024, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.4603129281040514, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.05075277679282664, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0187870924977178, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2621031429265615, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5381816905718604, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6127411803726681, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.041158674879166524, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 493
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43814808763268087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3605418243693346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6189272484363636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.490175809755506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15951781321916575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0561708945551731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24755807498588656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.534776983746891, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3892432118320865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1596216828660939, enabled: true}
history:
  - [0, 2.334545723355182, 0.04897728207509022, 0.2743223280935867, 0, 45, 1, 6, 10, 0]
  - [1, 6.733819442399488, 0.2665256775922738, 1.0808131902730744, 0, 110, 1, 6, 10, 0]
  - [2, 6.733819442399488, 0.4752666193840957, 1.2765149245229965, 0, 200, 1, 6, 10, 0]
  - [3, 8.599055673664616, 1.0891903787589374, 1.8546758862843684, 0, 395, 1, 6, 10, 0]
  - [4, 10, 1.3153097591602056, 2.1182310519132526, 0, 493, 2, 6, 10, 0]
  - [5, 10, 2.539338853868289, 2.740852608687102, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.3924696099178218, 2.563329596951484, 0, 600, 2, 6, 10, 0]
  - [7, 10, 1.721431894237449, 2.1115884360215387, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.6695777463530865, 2.260245826495339, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.9752538980942504, 2.4756323908840363, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.0051089083079128, 2.2965235706415665, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.8410169326000458, 2.4483415610209853, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.5071632959683954, 2.716548830659871, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 2.1842205351768293, 2.701510563407702, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 1.8321582459874524, 2.0414803234246257, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.4184793326890515, 2.3105297833513707, 0, 1500, 3, 6, 10.01, 0.01]
  - [16, 10, 3.40909002212555, 3.3270475210974864, 0, 1600, 2, 6, 10.03, 0.02]
  - [17, 10, 3.405295505108596, 3.5944974379389283, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 3.773733871190191, 3.6477202251975225, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 3.820694853192982, 3.699600406408847, 0, 1900, 2, 6, 10.01, 0.01]
  - [20, 10, 4.001523831289146, 3.7281956798542635, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 2.3589190801568236, 3.0811490901202467, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 3.800494762059447, 3.583208481438889, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 4.004575002787988, 3.8635103948179563, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 3.6956717700139934, 3.280859121964859, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 3.149556732522546, 3.5411192656217203, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.974910238978182, 3.738635388074081, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 3.3118239800017606, 3.67344753048852, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 4.734247662915675, 4.080994799629695, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 3.772993079886772, 3.7474662250373427, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 3.6087280382839015, 3.853529497900632, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 3.5377124923813654, 3.8638895468693413, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 3.6191299696621377, 3.8661051328422085, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 3.5443129324595923, 3.8416593030981074, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 3.4891763254940686, 3.650632513014199, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 2.9715372389601473, 3.470116046834362, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 3.159887819009942, 3.4881380944591545, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 3.7462799273360186, 3.5972558675556114, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 3.9672235401707288, 3.911229247911185, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 3.806598543175517, 3.5793781199223518, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 4.062055619389164, 3.667356224114131, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 4.559923663643075, 3.899991939589086, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 3.612476003214267, 3.7011719787300024, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 2.687510087063673, 3.0310381826907458, 0, 4300, 2, 6, 10.01, 0.01]
  - [44, 10, 3.3126128264119727, 3.7004469817458023, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 3.3159163694919784, 3.5907883832989196, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 4.061359417124225, 3.8513259132495845, 0, 4600, 2, 6, 10, 0]
  - [47, 10, 4.173079180080237, 4.108579147465889, 0, 4700, 1, 6, 10.01, 0.01]
  - [48, 10, 3.534040215947516, 3.7815408185006136, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 4.0290711001243515, 4.205905235621348, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 4.070142881184191, 4.0879022452555684, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 3.893696523003127, 4.036461368930214, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 3.485202090958455, 3.8155545327946814, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 3.548624385196983, 3.732980480933301, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 3.4369362955816523, 3.8787758790686357, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 3.7555194838354176, 4.032144397083292, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 4.0416737896923225, 4.273314926151716, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 4.559154944619763, 4.213047760301282, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 4.535649370274553, 4.26955725546777, 0, 5800, 3, 6, 10.01, 0.01]
  - [59, 10, 3.6376236404769866, 3.9342857299888245, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 3.82436219477204, 3.8385337781236983, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 3.780803527512134, 4.275786794802243, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 5.659678027016415, 4.328748479095339, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 3.4301526186885303, 3.8481697800723644, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 3.8917736698228658, 4.3229310079858685, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 5.141093801028295, 4.271543351410157, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 4.79012839484964, 4.26977419512207, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 5.651769344751353, 4.410485490681608, 0, 6700, 1, 6, 10.01, 0.01]
  - [68, 10, 5.479374969894684, 4.549223973177814, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 5.35458112861601, 4.543803721501202, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 5.192606829332916, 4.693842182641874, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 5.5358102719148246, 4.6597564271815095, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 4.269309551152998, 4.367219765754823, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 5.195794754318241, 4.510796973700127, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 5.372574462705151, 4.6685594123259895, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 5.028239424761142, 4.5171668685529305, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 6.113302174734145, 4.428123725855312, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 5.706919501552903, 4.3085337701610085, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 5.316968802176921, 4.57953204821866, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 5.1907235230394315, 4.489984210028805, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 4.774763305001312, 4.533747016537599, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 4.405001836960737, 4.684062288546293, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 4.372787793888135, 4.5711310700710746, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 5.149755787655411, 4.53371710820577, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 5.134402452294462, 4.5793748138274095, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 5.687640920708872, 4.508987702985674, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 4.918454804644533, 4.546176654278713, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 4.535349974436209, 4.441472491984791, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 5.807178246930451, 4.521874242990969, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 4.748138055042084, 4.488409006991667, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 4.548169729315806, 4.583112785602151, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 4.169392924002576, 4.47567077066533, 0, 9100, 1, 6, 10.01, 0.01]
  - [92, 10, 4.468149606770336, 4.372120423733468, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 5.565650805515368, 4.597847918702108, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 4.841865653391114, 4.466600477764293, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 5.408440582862641, 4.567815837119884, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 4.160875426513942, 4.563864248741374, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 5.529580061284214, 4.610851210259621, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 4.373987119363125, 4.574482181963481, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 5.468785144575848, 4.544032092206679, 0, 9900, 2, 6, 10, 0]
# checksum fnv1a64 4789092a46f6c02c
