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

rng: 2623550635421577338 10326579556869424339 13890504490608096139 2589741371125580717 3677428317799848905 5057038051240615872 6160407635932290432 11136783768640165225 3268174036298604922 16396031746110381260 1606834942842793257 15425840080721008873 1125255086413406056 16689104879893203506 13321445962270616028 12447740980680629862 9674593713602116475 8693174189993379893 15590747213872005903 13496912093356012756 8475979887774110380 7889532725293417640 12497603094695787816 14196789574121098422 15293221469096407333 9651880101771151490 18341101628504694741 395471713423564651 9366476622351505809 15419717757538174118 16876400916659565270 15580961943210808421 247083219646720437 6375979606085893491 13159751229528833388 17998590451850603392 9743618293831990086 1185828242521303367 5432069136736018879 16778627554548178136 11955191645083082486 16672857494612610745 1463194255135342415 18027469764208464460 11479294060987166797 15394665391046446690 10313645871022208746 934412557480392181 351037866627894599 17783013092657172303 5349851674624761618 18161218519116233851 6298394419977950240 4178271626710234705 11029594718977006518 17537521518119551257 3992345885029377331 6226182582417480015 4339486455327223435 186116068837141176 16553379560153433549 2955038458916682782 13430673185244237554 8289350323834730245 15417081859068669216 14464439221047789030 4571483810258831043 8855208772781904869 11809313375562947882 5348140918525508392 3308189924307255267 11490946508555055070 4910028510340786208 17054165670320396931 5691317015568893782 18282405654476541611 5270514863156440305 7029125338880971734 11301085393100518089 15495293691128034731 12155786879436451854 7479564664346269433 4042967229784169385 17096623263093293873 12831671113411856540 17505267591514788963 18012860404948662472 6992411407739352136 6130586990735426348 2949066859670426729 16095186682678801357 412440077194511448 16702434326407931510 12673771488244032580 14852591611302213294 8414905536418644765 2490457953304733350 14900317861621261462 3903602463979146050 14887846380166893268 14188588099543349072 8274117096218298932 16010851584153809676 4363514752475594192 4384680770492935203 4655664802308200222 4118742749596007059 7400977267844444936 3201917799693538876 8723751952274532516 1353787756759122822 13682960970207159346 10417587751365092439 16746397864994611056 3964965846548939850 8268470798406167182 16869802392805484868 191968341489847633 16852979492785975961 9815986525709779373 4037712422384559097 117255524777065988 5987074600727171070 2775363789497785480 12563939507038749357 14569666384490883944 4994057278753495805 6829059158229400778 6549625778433693303 10436212796906096679 3568734289536671489 14305046872863621634 6367367954087280169 18144777172703219254 4235155911626917198 7609328384538349953 4517174030677474235 18256531276653288796 12804359783056097464 6101474924321854190 6800107632367241440 3198997592663933285 16988280217020146870 7799351883233088088 11227428998938653294 6849792240703114270 12283493932528785496 2952452326007994409 2259125351054756682 7760333281948285109 16762716348699697049 137541813254340015 13678387403525018831 18060775809449589514 16015641106008014911 4565466201942628512 462355953690787022 10819918072757188229 3750344266641389301 6845863385826420429 10503208659453684227 8249453810230819701 8521930969667431349 4893100160725810848 17520840508959912977 17316777501969444823 18320197635881070693 13497047450782762906 11974263921749989513 2684438658153583854 15951605281781365636 4159777641633461140 17843315198123342827 1105252443290441345 4386057307230687864 2488831694875438682 8638400320030214087 13465633437342978530 10919712939932821441 9538085373569678901 10044702542970039187 6193865255198683169 1367819655964701556 14659219189797345766 2892756853337204283 11395373638775744797 5428539438314686823 12724305977092878209 7574392022426058791 301811712447833088 12083026099997449946 7030258209807442210 17515956713111637460 16422995552157558976 10940791899054561395 6650460151266860615 5232813854021848500 2734241173515651396 11173742287459693330 12139825617177108834 17519071970820888892 12233899211410937799 2151138070405950963 13108201125373317623 12294656222455837167 18378216924903086475 6704294599394262794 14605957901469579629 3536144039043780490 4865772399421267531 17268895563488604827 3680094891844150910 8181831223580344876 862106104390818445 4522204236049838461 10880088338657573993 10714246704834798804 651172399208136178 2168025198344156985 13991828928411332590 2345017988805700804 13374092492992240509 7309957001111533414 7814923694989116171 4974785285582044656 7353193405860141211 6130915768255923910 15399505474382016600 1188569319328237024 16177571619742886047 8288280611904583927 17323688396416725350 15912682686459438215 10344366345849858104 3222128884113942152 18437769912738540757 7938089848426770889 340407077385720320 11763864632038290503 13713802053011984525 3946026373474401677 11496457807374937844 2467101173341730218 6601233103648849454 11437534884606318226 18335122090173585329 14302192256036413420 15526054184740077850 1564897417822554997 9010624673589532089 17465741601352303920 7161069741334682240 2196427267360373330 14600352488622862026 3622113013778358784 724320063265055175 14577805610533407072 1474104822778158589 14365277850234318268 17035383254041886107 14636194921959736625 2908879811460071852 16037342518913732002 4963343462824390441 3084732907996584520 9075436339714456987 408380773984864105 3048859181120212140 1542332513374979899 14778802027808423763 17451683433872530133 8695204962166460170 1055195856494397030 1897841551224026999 18090220213973737567 12340403569800278169 14812640385085571596 11909267778586870779 12727492414649757716 1680044795080113999 2974317669515739173 7570512360299947498 15024387544443008822 8240074358152573930 14122710080741899202 16930580188961229140 14558084373322851796 5484558591714549252 11029919114392785529 12770879797025821076 16530347967575247997 9117272520722977560 11401431014344257011 13457833494799600657 1922568390807296846 5460121117407143639 756711861675760823 17781085138825977933 1060183172083631141 6631454734502105965 5232616249619983125 16311051288236855045 15512075895396733009 11631497073155887784 12330241487044409291 5666926799451161785 5466909253066582115 4717367072556103787 15136582268930499196 3197847540180319788 14908372805757412307 8453764374779216029 54
next_genome_id: 10000
next_species_id: 206
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 7, 21], [10, 6, 23], [11, 5, 25]]
  splits: [[0, 7, 9], [3, 5, 11], [4, 6, 10]]
genomes:
  - id: 9900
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9596187207606511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45331434051359715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6676339904096942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9475067575602059, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1435456092425702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8091502060146711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4894039188356519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48827982085426036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36159568910531203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.027023852239148327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29040397065531537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8432849193562488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0143459161240731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8823779939502596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5927038334062841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.079285965506031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04066773443377104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9446172737866513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04156745630815162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8780678009353313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2759584265954881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35701665014582384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6495389227178656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8675701660532324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4289585996259353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222157655361593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8613516576105809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7259192236453269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.038313408668232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16108219903230553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1514059736978286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.780271845863513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3337973341226197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08571411366889181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19498782691352068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4191250853139612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5672947627453355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2184201626080104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.671314950718745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45478677683158397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37848345228565194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9357533519249495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8990151698573495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37062736560735193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.368407086718329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5646881816744702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8577405963324336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.134174451851861, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2170862784703746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6416279232270486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2603223311491224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1393372298907188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9910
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3281123276031567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41362146552922724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9248798719752653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1404259639313805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1533720853309894, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3270302191231658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7217224483354412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19812417023109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3963138569932001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02461934303122812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5274767939306542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4174243515996867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8949148035393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6998696953804449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.012861106581593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10576351211537893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3274866566286801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28753093924415685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08867922971852688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5622543351461036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4642343171371367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6644873144892289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5366758591536454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9435877688433985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.044195692445209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2567314561048233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.89764024411426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8333353068390177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0817829193688207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5646881816744702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.015764175283473958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30152165915890994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6675660376807393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7768967063257645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42362793176691893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8903653347421744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5714805393846933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.134174451851861, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2170862784703746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3345490351483252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5855413975756916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6126794713226955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.760657329737805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9876350807054526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41951945107706945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.206363235125031, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.038313408668232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4299849784075976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9792186792503772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5622543351461036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27781792433640673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21890648676458382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122659606599415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36401097525465537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6371306238336711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6922821750269639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2783599076830894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.05894696696801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.625305346941115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.461150633289248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744483768918004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29132567001758125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8333353068390177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3776189828993284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0817829193688207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4889271247086661, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2551010106322682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2266057026124857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8748553069111309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16537879814334525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263873874967264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7641083587354748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6113847705313977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4120391150424905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5498098696423663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.79678360492448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7892467734645017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.835533796784054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10366306453506069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3366976797682534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2691213411660942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19986219128719418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5331709177124306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7374315934482831, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0548206579563484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852254967480981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.879732616222178, enabled: true}
  - id: 9922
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2879399578600894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.413235247820157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09774552960714655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1655476663814928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4477235515799328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0050146707889374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45049165158640436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3923321920369881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7602925888637149, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43599873522016863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.321338683590888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6998259088965253, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07926203935891676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04009048504104264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30846616791075954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4384724773965583, enabled: true}
  - id: 9925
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
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03861171378214767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.705471624584249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1075396985578458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8431273634255028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0659944464230722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1434653375222257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9271117736566316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.854579435741831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9226649251480423, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9357533519249495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2015447330912725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5646881816744702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.039276184574232154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5083602205851546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6823521944081878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1333802631300842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.134174451851861, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7739272057313563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9835835716241653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29132567001758125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8333353068390177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9273029060128863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0817829193688207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.670863301122582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8390893519289091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1075568322692515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4123742458854448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2551010106322682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5805508118670084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6588990835605825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2186988865706495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2514749710538947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.995991747051819, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7072890906313646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3376150209594835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.578216193651171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46919888265484705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5646881816744702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29937051727570163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2768624246134905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2669392991227006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.134174451851861, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.413106931062454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2170862784703746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5189246223666246, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8601704261844847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.643336933805318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9880846383358106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8229679511280614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0340178224655992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.045555286668235016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.160579861666891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3014323745422853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8329119202738047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6273797516514381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5119640197580998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8015972881103708, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32496895602415354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3049705965927603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1429051102555952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3923321920369881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6358423966322394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5888360434103573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0660825210999088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5032730409949262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.786093963953532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1686192437232554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06639210247289057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1779108280088724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.276713814840772, enabled: true}
  - id: 9932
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
      - {innovation: 0, source: 0, target: 5, weight: -0.24889624590385165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.845658871385409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3274866566286801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8844517908678255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11443805958444353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28553511964567574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0404069098919408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2170862784703746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04428265345955962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4920702567127215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5856070193732392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23213231981040344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9790476217677146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4227289242911749, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.461150633289248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14547973573465922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6096509108587536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0827179433840524, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8091502060146711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9033603919701253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6358423966322394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2081510241209211, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27355303640491635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4582569951909332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0660825210999088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.611906920068296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6814113958998174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46921114217260423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5439334596012162, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.276713814840772, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2507980185054306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.587120001801039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7575424549003711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.21886646434585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7503157620732904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41010553996803745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9028903044972829, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20063540527961765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7958712763654434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.527169305901681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9469635323868051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6980775940595431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.876424413359864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8591904861775645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1692770624745867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8733946430879488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1310316686906456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01844224651014925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0050146707889374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4501270026292386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.915535648872748, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29132567001758125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.39320577604906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25332367220469487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6944501185582137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0817829193688207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6057512463541515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18714097420025785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2551010106322682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2848464178398681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6802281989279693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3923321920369881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5125766165089715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3841037499616011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6430352146868934, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6347821237042743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2923204738464715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.288749525985252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3366976797682534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16403060776114053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0050146707889374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0548206579563484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.266492369093084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6657640452162799, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9654135172128901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0472313934005153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5375855995416137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3817872270776721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4639251161887356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8496776554520864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38237223366461015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.012856264451565513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5338232663224516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5148779603740508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8733946430879488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7898271164114812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2095932152432824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36455073143307776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.991573864954303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9812569030515731, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9001702043397666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041072170375624675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08867922971852688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4811897836078547, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36401097525465537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.798074196856524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0660825210999088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42403394449986154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8900285749799907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.461150633289248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06639210247289057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4354684282648417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2503166699669364, enabled: true}
  - id: 9945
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9526969405860987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5250751314806582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5646881816744702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6054523523376477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5073020879191457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1091116197024937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6168659834892871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2172438078327843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9836820547731336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8733946430879488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5278895340841707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3827328101544214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2641821614034792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7976272771914845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1192772002529567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8962329223209029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2490895177371373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43301162313951763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1061701979731535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6136682807246179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7580150126965077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3155643792470868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9373292458639981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9701337761189122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45542139470153487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6592793161358819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16351265228534223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3923321920369881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5622543351461036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17590348932977268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1147766364592844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7896056467258077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7892467734645017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9704834576982173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8744302442965519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08284272045196955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41251951053193187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15460038239468699, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.05894696696801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6831725135741464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5575144082756401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08594339650185856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852254967480981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7892467734645017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6634378931194771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.554843426433284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08284272045196955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1831733130006341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.343090264031212, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45307601663261354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9687133422970942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852254967480981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.359129115015282, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7003420323155098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.191566304974084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5622543351461036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0817829193688207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16035775229072063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1868489334272354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1853743788188034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6675660376807393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2322473180267823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14747539826412748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4480375549972125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.718889432332308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2571566656237426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36776154793248383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5704480688829174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04860472828030604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6333811385944632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4919040224798832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5585602762541027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0786829324477814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3185364113864178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0608702134450394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2962336034467481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.022535426060369235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.558288910425165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3344738229948384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31749953931033603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.993418520152556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47929036713650564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3665569922681753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026383923893506064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08284272045196955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.014941070941891121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22411898847536088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.324125863274022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3427948559069294, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.369423380852633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6165097352758462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.189193900951534, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4092909263819716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7784594885921164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08284272045196955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6369567489796456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3366976797682534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4076603323125583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1622897910091212, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06639210247289057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9058596293220108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.256020218525618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6654169537759764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04890440201167855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0029666655085568983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4061783908392411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1441832130354834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1446379564278055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7381516603747512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.038313408668232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.492659048452575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6203049219005288, enabled: true}
  - id: 9959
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
      - {innovation: 0, source: 0, target: 5, weight: -1.5545499892058148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5345483172821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7899347145640498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.038095422660136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5155748673838827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6325447795569753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8526035788685589, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3130458596602184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.134174451851861, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.512175328601689, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2800189433722376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7749056369173148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21234820604068314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8718395495643834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3520360834267784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1905484431726803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22661403624035914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3223856874139185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33836237980481165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2061394349454266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8333353068390177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7871669328469046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9332586772535033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0050146707889374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4265111881753738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.527692718790046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14674213038841932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.565522873504531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4833902181732701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06113956900000839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0050146707889374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5285237487441145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3860893601526364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6676069344773122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018598902502458325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40397456585259905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.56206182527117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8364941644718962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10143507028754906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28438164960868023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6335926764967486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4835304310771219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9473282420778033, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29132567001758125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7229476407957007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.936095917291526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6021160471216555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37558976568878866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4484928683758292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.05894696696801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.461150633289248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6675660376807393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0347819940498786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14747539826412748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29159994234031034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2640256544799633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7117214789256967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0661737790003654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06639210247289057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3686370614337019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2170862784703746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8091502060146711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6681100750716954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6358423966322394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162255655393325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03987641296703637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42020667515545573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.019693691886887077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2286967911683657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2360657455674464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13575669626784126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6404324511858126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06639210247289057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2336716077625125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.276713814840772, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5832541307782266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.748612972730868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9704834576982173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23360984653927852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.578565752104078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.069903772197972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6461691768392435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9991767208033382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14747539826412748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7237524027523532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5395650724134373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7651699363508315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40461730439953925, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0173581227803992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7323960556077271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1304271986780151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1109808221588764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33817875568065303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36706948175414467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5754023781465907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15742027793070767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.8320396196733753, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4280065628305434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34711887892045695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5812573201968663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3503975715393094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7419805163309474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3548617767840798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.444415178313043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.793769041443859, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21462873151711556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1157902659116563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37951731502516406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.288749525985252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0564716439503965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1187091293689565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.05894696696801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1078303822076618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8468868248887054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7892467734645017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41682040642998425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8333353068390177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08284272045196955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8697164721758368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3366976797682534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.050675746470629945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5271871377503767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0852055200388318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.953698663155745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0794508105957452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3643552410955454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05535126703865048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26872975000483934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14833814838085235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8091502060146711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027703478494304656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0718684153834628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0660825210999088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9525316753514803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.035985351270986066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46921114217260423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06639210247289057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5463073198161856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5706852045693848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.276713814840772, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.54806941514259, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5205155968826523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0805805126185892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09121680716536151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3274866566286801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3421768783465695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3051041553875575, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30394401134302673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14747539826412748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3561181725489114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.038313408668232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.531509720600946, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6382791873790605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.016366232876311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10919008034316213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06639210247289057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.03050995792824, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449151620026777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8333353068390177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5037959796108371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9524839663951115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1180125693783878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3173275283596238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.315452969193613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6675660376807393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.190374023226823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42786369316813666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4047121015262791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3152808490890069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4578867905858024, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0990676674633293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6135250825139045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3013667263158564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3541299141864183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641258888101881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8957060905840697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1234303737953817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11804321510459054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.343626957863108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.134174451851861, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5049175880338924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2170862784703746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 9982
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06337160706242873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3452841455247173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08240578934355192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7297642504522194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2752267677337454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0390200821460658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0392429013270263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.564144854678022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4525046656153079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.288749525985252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8734290693168736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0756268592265976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28489299246763367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4519145653492237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.533917539660603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0050146707889374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31222417825438975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5682778976552867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3923321920369881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5622543351461036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09203031880881153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2002958941418181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04145670380382782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.336105072807762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3751394319881103, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40397456585259905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03155525648974489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2937246592708171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9985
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
      - {innovation: 0, source: 0, target: 5, weight: -0.11726886066842668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44530652978225405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9632214563475652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0444931296064563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9312256403042324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8846988261781494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2911404136432578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36401097525465537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8985760704061856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8725435124438323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.05894696696801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8186429333726766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32196930524952505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7006041596979553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6029333405328642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0375449162336416, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9442907243744395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9704834576982173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8088652291505061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6245447673112474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5207446591903763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4167021963995715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0548206579563484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.399118538570116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0144427145000483, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8091502060146711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0548866837013529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4866976336635452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3218388005217751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.478116761562921, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03188673038953933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10986144805966039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0022917593865537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0879441530744774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.012345953584538188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.521951425838883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40167087134683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11291421450072747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4138123103969687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2551010106322682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6675660376807393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3251848026615565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03981751726195351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8609321048186941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31689209424642206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13594276769922753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9615597959778008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.014225515238301956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40397456585259905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8893600346170754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6844342186597676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5093722126989353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8733946430879488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34074112224310926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1189880508298059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10305189147870039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.019235033713015826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3274866566286801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9881002873940301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9042993174864444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37386000393118873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8679120125565718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08867922971852688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9992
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5473014302916326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5715644955248096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41949608402683314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25228615870699106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8225438370053739, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.650078182549845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5702068658042636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2310509393500399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1621150329339196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10951218201178647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4450778767150338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038648908924417094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8141428563179545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4081791786496325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6328566536100156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4945489893055568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4464324758213671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3833750676733651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5177651055196609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2657271105966054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.29169171848936, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4427561142114915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3846438240060438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.388899022842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8710122238952159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0366663760575705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35798910864331096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40397456585259905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08783208596740372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2720184172003635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4522812596491024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5758340111454077, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.370965420282557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8502161737047254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7104191859935993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40296277324337426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934991985879557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26160961472374256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9972750071161633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7065489519078268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6625015028166485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23243880923853633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6456483684166394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.155849157425218, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28306834245934676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29321792356950094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047232587989137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.288749525985252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04370438734627334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.887383642965327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49136734257825704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7303893518372806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43835991421945786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10380748165381315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10397843694618847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8610003578501138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8298103827833351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0080627911641566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1441187493139022, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34362246025582155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672798189977144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9919471598636498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2586352208856926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4451989406334196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9814176183369521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6363755675167959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08030866412019286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11101083208541986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.05894696696801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6747314997601104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5903224744174087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.739765321690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36401097525465537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6627438754298405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.756017698389836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6385651401408564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42625114108311674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.724659831672816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42223696186825665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.423643100936062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.281544893521841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.461150633289248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5682183615430503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5342859653949212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9357533519249495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.522877561418484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6175628598445495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5203802958408694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33694584406812605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24611584991113755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6794822955809288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5831851962007999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.05894696696801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38736553694969106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.461150633289248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25413550248817895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8283753259083197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5613018128546226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
species:
  - id: 0
    best_fitness: 0.988774031652978
    last_improved: 5
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9906, 9907, 9909, 9910, 9911, 9912, 9913, 9918, 9920, 9922, 9924, 9925, 9926, 9927, 9928, 9930, 9932, 9933, 9934, 9937, 9938, 9939, 9940, 9942, 9943, 9945, 9946, 9947, 9948, 9949, 9950, 9952, 9955, 9958, 9961, 9962, 9963, 9964, 9965, 9968, 9969, 9971, 9972, 9973, 9974, 9976, 9977, 9980, 9982, 9983, 9984, 9985, 9986, 9988, 9989, 9990, 9991, 9992, 9994, 9995, 9996, 9997, 9998]
    representative:
      id: 9848
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.09682686088664683, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08436536016016061, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.0826867581319153, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.250272090117142, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.01989769105208744, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.34080356290851666, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.34036652767905695, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5113423098479273, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.22354573146725631, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.05312646583775066, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5299778393644824, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9235294452291148, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8014395337630716, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.356490319805923, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4567100625117748, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.11451577526898049, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5555604730892344, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.3082948355940514, enabled: true}
  - id: 167
    best_fitness: 9.35144591991186e-142
    last_improved: 94
    created: 84
    members: [9908, 9915, 9916, 9917, 9923, 9931, 9935, 9944, 9959, 9966, 9967, 9970, 9975, 9978, 9981, 9999]
    representative:
      id: 9826
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5044189754686582, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.039028496138291346, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4705287716759156, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3821249485550894, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7896964440016687, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6988525961220777, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.07961279508033192, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8429920028225941, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8642447957716306, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6312035499935444, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.531963989995446, enabled: true}
  - id: 195
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [9905, 9914, 9921, 9936, 9954, 9979, 9993]
    representative:
      id: 9816
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.29132567001758125, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6243830563002166, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4234177994857631, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.015366226512934, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5646881816744702, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6470694347390914, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5077309201272209, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.563941764885887, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7021335116054552, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5043782288582983, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6933690561388122, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7137462934309652, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2170862784703746, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.689807944442556, enabled: true}
  - id: 201
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9941]
    representative:
      id: 9836
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8733946430879488, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4372491394268838, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9794576569987263, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9443925492144134, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0435695101520863, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7260740281079888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3544335930981902, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3272558371806036, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.751970886931574, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1384927382013149, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2760000476724327, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4266997360400996, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.461150633289248, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7825189355775308, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.05956693115623035, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.7921538233995453, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.505244651265162, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4057901395079651, enabled: true}
  - id: 203
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9919]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.29132567001758125, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.01821982357189, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8333353068390177, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4010908439103806, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3776189828993284, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0817829193688207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4573881610304006, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.14122436105267644, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7436626083898121, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4545847134502795, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.419081902849178, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4889271247086661, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2551010106322682, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2266057026124857, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8748553069111309, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9981924063668048, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8728349817518074, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.9405576670829165, enabled: true}
  - id: 204
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9929, 9951, 9956, 9987]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13948588707743306, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8439666440152416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.9061664033744092, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.09825052196247597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2660706574677205, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8601704261844847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.643336933805318, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.470400362460897, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9880846383358106, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.22675447106079055, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8229679511280614, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.0340178224655992, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.41571681076842354, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9554441625295325, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.045555286668235016, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.160579861666891, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3014323745422853, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0993535454281593, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.3232120890250307, enabled: true}
  - id: 205
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9953, 9957, 9960]
    representative:
      id: 9953
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.683236198582573, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2322473180267823, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3438786823749365, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4784564635981543, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.14747539826412748, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2744701766390003, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3673127377757246, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2727169564047727, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15625027877471764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.21147489434917352, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1812178403000972, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2894267790846029, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6285532896172743, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4480375549972125, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.709073726753961, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.873562698001213, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.7481407509556406, enabled: true}
champion:
  fitness: 0.988774031652978
  generation: 5
  genome:
    id: 599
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
history:
  - [0, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 19, 2, 6, 20, 0]
  - [1, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 100, 5, 6, 20, 0]
  - [2, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 200, 6, 6, 20, 0]
  - [3, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 300, 11, 6, 20, 0]
  - [4, 0.0006252150377478516, 1.8756501732164876e-05, 0.00010665368697709771, 0, 457, 1, 6, 20, 0]
  - [5, 0.988774031652978, 0.009900244617284736, 0.09838055616384589, 0, 599, 1, 6, 20, 0]
  - [6, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 600, 1, 6, 20, 0]
  - [7, 0.988774031652978, 0.009887949397492895, 0.09838175297176276, 0, 700, 3, 6, 20, 0]
  - [8, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 800, 4, 6, 20, 0]
  - [9, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 900, 2, 6, 20.01, 0.01]
  - [10, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1000, 3, 6, 20.07, 0.06]
  - [11, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1100, 5, 6, 19.95, 0]
  - [12, 0.988774031652978, 0.009887786873686936, 0.09838176928511776, 0, 1200, 8, 6, 19.82, 0.01]
  - [13, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1300, 3, 6, 19.73, 0]
  - [14, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1400, 5, 6, 19.91, 0]
  - [15, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1500, 3, 6, 20, 0]
  - [16, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1600, 3, 6, 20, 0]
  - [17, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1700, 5, 6, 20.01, 0.01]
  - [18, 0.988774031652978, 0.009887740336198868, 0.09838177396122066, 0, 1800, 7, 6, 20, 0]
  - [19, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 1900, 11, 6, 20, 0]
  - [20, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2000, 8, 6, 20, 0]
  - [21, 0.988774031652978, 0.01977548063318809, 0.13842836443139817, 0, 2100, 7, 6, 20, 0]
  - [22, 0.988774031652978, 0.00988774034716863, 0.09838177396011819, 0, 2200, 3, 6, 20.01, 0.01]
  - [23, 0.988774031652978, 0.017388342905403042, 0.1228832385125742, 0, 2300, 5, 6, 20, 0]
  - [24, 0.988774031652978, 0.009887740316529784, 0.09838177396319775, 0, 2400, 3, 6, 20, 0]
  - [25, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2500, 6, 6, 20, 0]
  - [26, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2600, 3, 6, 20, 0]
  - [27, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2700, 10, 6, 20, 0]
  - [28, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2800, 7, 6, 20, 0]
  - [29, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 2900, 8, 6, 20, 0]
  - [30, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3000, 3, 6, 20, 0]
  - [31, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3100, 5, 6, 20, 0]
  - [32, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3200, 4, 6, 20, 0]
  - [33, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3300, 4, 6, 20, 0]
  - [34, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3400, 7, 6, 20, 0]
  - [35, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3500, 6, 6, 20, 0]
  - [36, 0.988774031652978, 0.019775480633059558, 0.13842836443141715, 0, 3600, 4, 6, 20, 0]
  - [37, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3700, 3, 6, 20, 0]
  - [38, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3800, 6, 6, 20, 0]
  - [39, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 3900, 7, 6, 20, 0]
  - [40, 0.988774031652978, 0.014427126526048177, 0.1078387759242045, 0, 4000, 3, 6, 20, 0]
  - [41, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4100, 7, 6, 20, 0]
  - [42, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4200, 9, 6, 20, 0]
  - [43, 0.988774031652978, 0.01977550053978446, 0.1384283615877408, 0, 4300, 6, 6, 20, 0]
  - [44, 0.988774031652978, 0.01038466360699884, 0.09845604549312012, 0, 4400, 5, 6, 20, 0]
  - [45, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4500, 1, 6, 20, 0]
  - [46, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4600, 1, 6, 20, 0]
  - [47, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4700, 6, 6, 20, 0]
  - [48, 0.988774031652978, 0.009887740316532128, 0.09838177396319728, 0, 4800, 9, 6, 20, 0]
  - [49, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 4900, 4, 6, 20, 0]
  - [50, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5000, 4, 6, 20, 0]
  - [51, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5100, 8, 6, 20, 0]
  - [52, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5200, 7, 6, 20, 0]
  - [53, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5300, 9, 6, 20, 0]
  - [54, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5400, 8, 6, 20, 0]
  - [55, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5500, 10, 6, 20, 0]
  - [56, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5600, 9, 6, 20, 0]
  - [57, 0.988774031652978, 0.009888068909502862, 0.09838174099268139, 0, 5700, 8, 6, 20, 0]
  - [58, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 5800, 5, 6, 20, 0]
  - [59, 0.988774031652978, 0.009887949397492895, 0.09838175297176276, 0, 5900, 5, 6, 20, 0]
  - [60, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6000, 7, 6, 20, 0]
  - [61, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6100, 3, 6, 20, 0]
  - [62, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6200, 5, 6, 20, 0]
  - [63, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6300, 7, 6, 20, 0]
  - [64, 0.988774031652978, 0.009887740316532702, 0.09838177396319718, 0, 6400, 5, 6, 20, 0]
  - [65, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6500, 2, 6, 20, 0]
  - [66, 0.988774031652978, 0.009887740316544675, 0.09838177396319589, 0, 6600, 4, 6, 20, 0]
  - [67, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6700, 5, 6, 20, 0]
  - [68, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 6800, 4, 6, 20, 0]
  - [69, 0.988774031652978, 0.009887740316529866, 0.09838177396319774, 0, 6900, 5, 6, 20, 0]
  - [70, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7000, 7, 6, 20, 0]
  - [71, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7100, 6, 6, 20, 0]
  - [72, 0.988774031652978, 0.009887740316532279, 0.09838177396319725, 0, 7200, 5, 6, 20, 0]
  - [73, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7300, 8, 6, 20, 0]
  - [74, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7400, 5, 6, 20, 0]
  - [75, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7500, 5, 6, 20.01, 0.01]
  - [76, 0.988774031652978, 0.009887740570999667, 0.09838177393762228, 0, 7600, 4, 6, 20, 0]
  - [77, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7700, 9, 6, 20, 0]
  - [78, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7800, 5, 6, 20, 0]
  - [79, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 7900, 8, 6, 20, 0]
  - [80, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8000, 6, 6, 20, 0]
  - [81, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8100, 7, 6, 20, 0]
  - [82, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8200, 4, 6, 20, 0]
  - [83, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8300, 4, 6, 20, 0]
  - [84, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8400, 3, 6, 20, 0]
  - [85, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8500, 7, 6, 20, 0]
  - [86, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8600, 9, 6, 20, 0]
  - [87, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8700, 4, 6, 20, 0]
  - [88, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 8800, 9, 6, 20, 0]
  - [89, 0.988774031652978, 0.019775480633059558, 0.1384283644314172, 0, 8900, 7, 6, 20, 0]
  - [90, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9000, 4, 6, 20, 0]
  - [91, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9100, 8, 6, 20, 0]
  - [92, 0.988774031652978, 0.009887763677656022, 0.09838177161559063, 0, 9200, 4, 6, 20, 0]
  - [93, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9300, 5, 6, 20, 0]
  - [94, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9400, 7, 6, 20, 0]
  - [95, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9500, 7, 6, 20, 0]
  - [96, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9600, 9, 6, 20, 0]
  - [97, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9700, 6, 6, 20, 0]
  - [98, 0.988774031652978, 0.009887740316529779, 0.09838177396319776, 0, 9800, 5, 6, 20, 0]
# checksum fnv1a64 10aa09c8ce2fd2f9
