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

rng: 7578578968345793279 10692706244560741619 5591295560634623971 415493246283758366 4622511793747536890 13376800098979188544 11164474507260093943 4113014630014081005 1033947299474562889 166133675966660208 1774812073692276000 162516565105718753 18410138922286486090 5481796459814504689 454563460581939188 13618272746657980779 14010761629819152180 4029470895333542100 4139149412597500895 17583921506948128875 4014468091633184478 16603201680903813821 12841283762044070234 10619660930893357231 10960967319050751697 17669820532857599379 13851732721101387668 15389631355249648463 13786372326418484435 10673874210257999631 14968300503618466276 9905761607899791597 5654553864419209936 17223125361817423426 6102984916110042714 14829739101848115815 7121521683380175726 16530167764864825453 2429273192322656775 17766382775365064991 13677547676838841214 5444521513202960074 13726887412658348911 9606816689657988408 13054810569082436381 5824151864881349721 14138874990056109981 2954577181808463532 12768001986267284429 15890379894785332346 6852257519786651436 6419111106828725887 14479029260732704281 3672742988635806881 5236715955003377255 4873599719876255408 16460949963532307103 15790577450078826850 16558882017541369548 11241186182929936853 4051077795216786420 9875622364016877821 11084424029070208427 11901766176855006783 6170635132967090146 8866296004337942098 6664850556955639299 12760319429054135014 1476627961660843812 9501333941326170492 8197034686538929953 7696314544772710613 17111094475475862034 15980278697797969349 1358186457995001278 18259150380987183103 3053251094200950623 17863066987152654866 3489405870627772017 359071228388789808 17974807620807818403 16750022518663309167 13880096600403555954 4470136527006685645 1790155539916028355 4427619720963064515 5551103858784150344 18088023559951708415 322210518249361354 6818559317668817272 3755519337481469877 10445032236171496585 6220450307377928844 6995916832084625224 10495823157840282990 11255102311766780284 4758441121064583990 13454487160972340455 14416309642265452068 5845962065254141664 6360072092108523712 3621273458918837644 5851626866648896669 12357911580737464782 2645575601082552553 15360454664347250270 2402452086194603111 4933726653949355961 15506533786947766568 2252449036618563584 12358789819132696175 46115026663704905 9423406950235957072 12923029145003819733 8048762122625002396 1835663097414910922 819350080393716791 12439740514096905049 4565895301187293395 15666043009380209578 12352986826477193172 7282646423673952810 8826845275397913148 17582550852844009374 10137067250529502461 14726966260138820710 12946286741926939257 11117749835390729501 8682919017942529760 9851935876220661 4084996013683205893 15399576663994201291 11500791443689986043 12158898684594477884 10480142418819232838 9769269841246040254 3034813551659265064 6932236698328858824 18416238041424418331 2798067844944904628 7036659045394691263 14983077805369796479 9114634338353164685 8906939943764842402 13250259802583227253 2686126116172455612 16015670003782329127 12757485440485737539 15815609339830980294 718491424305289362 16356625659431394150 8627653444133685751 9205283779593578732 5233025993576221985 565067927183766672 10707714922537403893 2061914510571390386 15994901546106686721 851362151341009761 17043976768408527205 89908096903643177 12646794241263745796 3572543879664944830 11572671246705676372 15705781469421639212 7852690452314495271 5403760636074490371 8713058588298186626 13510975749117931318 12896374795952081329 10297059430773887195 4540110257385309369 17633427988144148221 17380247193600482381 17524246852917321533 17956942930618125052 8178295762462240976 14625477527897178174 16039890701646320177 4191776901165514995 13040769143005377244 4494451276470291579 16929867693537832952 12958092938044254430 10546322137015300232 10688772132721278275 13213666259284461730 16251850529318658112 10679516941002357360 13512211999121413481 12405086470510953021 3236455855880910432 11055036760332199542 10549502765439487140 12722338720705227554 16040755228450924467 15815766805211034172 16618141196688411456 3248926049690072135 8619137607559593979 13669218994202780497 1081222911334737844 3704325833158077699 14978483998800092749 13272088988144527384 18167215694442220826 688779356495273873 11985976687120227179 16776894448798105522 1762644506365848069 6986734712448941724 2085789524904397466 10074362209008966832 8986842186800138700 9300442058244523658 5576414942371904422 16315685571059660842 302129752710694202 14823610867963439854 11086915120623111618 7722459938412655912 4637966878514064951 16017671662981623579 17349907451144211387 4872454261830155714 13415763071130405346 10740314503939174512 8085983885894054231 11442707725946800603 10760752678566671039 17813359862214549131 2879015582256837696 14795334962996514303 146498755125087141 6033735241006731634 9890325057210884034 17101418161118728455 13589497386372545398 110787495937120995 14178633611091578834 18207327563543308610 9135337427759484457 5295547942712640184 5023665383851135856 1770004204992327796 803691691591552188 1968587817949395184 16263984455806754365 5606300470702585529 11432400769566369567 4342816754006211378 9858996300302033719 4641250278947233326 3740564169908410827 16810321385830293722 11003273131947370229 3553310052283900467 4351395011401788945 16790358703137728998 7301523607845261374 16200960584543697478 9847054103617735234 5428918360663890906 6460089533769457035 7620464701133892315 8875111361016839930 8700386969878833524 13002079776393259078 11809831009829865037 10635585375190149704 5159902697036896173 269807378837855181 10895654012184288728 9714335290880027932 17796602713292634689 14095556268172707737 1284067399909354891 15077035211259147852 7156647125016417334 2638877439821056193 44971386628691069 3679335888492893652 14090862045243011711 12268405888113298440 14366568737409499366 17771493729663504781 6730974265966184178 5204072030993472106 13227203941839162109 6972795112395057694 17456797513980866608 15939545816518666339 8079542185077943301 8940102124684631351 11460067843083520174 12052563626441036351 16543939952202191389 12654231372905427351 17561798623358833691 7181058672642508928 7867668557239512786 7046249688209688182 8157606788797293843 8624440545433545588 12554811125563232985 16482270936233871212 16906626642516431430 6457914397049113097 1528195851283302723 902512542211400542 10067005738012742254 4067836038102676835 2
next_genome_id: 10000
next_species_id: 193
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 8, 21], [10, 7, 23], [11, 5, 25], [12, 6, 27]]
  splits: [[0, 5, 11], [3, 6, 12], [3, 8, 9], [4, 7, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6624388808297215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6611963031860069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7723175689168555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5104932477315463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.065441322821182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094729373150882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3650465484383643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06860643094688468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19741080348919715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.621322224324109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5158060371827504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9494367532908226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6627368299293889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06109006748557139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006910071939448398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1267150310347507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33481273870971323, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29463833588387006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29375209930953816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5510978119914198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6634851832185528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3373523355090653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1078416163717577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08408278021864315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6217110990826564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6548391251720163, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2539656234845586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45920100015578713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.002752221168998481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.819639308634885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435382692883688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1280382885887268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4272417987866386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.297839560178679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8538147289257034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47762390397650567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4131152551673859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6814218709964106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.205010184766741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.037461340862504466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27069683758079266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23669128740842493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0643890714534354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5666954344676849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.266137965767473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1424437209681098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.795062341872744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47830003924845055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.257150541459782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009945602602674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8504973786103363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5489651529436351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3290547430892443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3462136227779954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.731157788126727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14130826710002153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.163793625346282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.004598612680443204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597036511873472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0673367318751315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7555261647260498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.045040801716761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8057152763149655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4692117019798193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3189991527304632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08727375788675062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0926274651826815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.197662556297363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.910236339553467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.494645280178237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2856442840580069, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06752554683135031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9535934285437581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.643173997574138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41422041479608973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9595207720922156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7446550496111854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8682613847563019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11805541347116821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9414858755845192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.988719348787299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799448366173472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3018731177963406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.048263521459022796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43653329321390405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20318252609134282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6834745178376456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2601279432582424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8873053532893793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147365886003207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5060888019933575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3313928401513081, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01509591829755913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27390666836743477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3650625550038282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5986437807668105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5121497126573173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33669721807567904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.892371118398429, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8538147289257034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2660789791792877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5404544598943803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516474085805589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8298243440966302, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3282125849032953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1468390415784118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0874717961315064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8544191165470002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18457806942932337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2720526765139262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4333585149451868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28747637108303176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0599721443099206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1654651875398825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0093112328129816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8279397335228714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25968237119280396, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0867718492406821, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15287274576668541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147365886003207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47762390397650567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1959031322889448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5179306561223532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24682915954357443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6985731363391459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7604792326219583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.94794452173278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1280382885887268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5173787385947874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.297839560178679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.63148878869251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8791617569010397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.651610604053384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7421056312496341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5929519222823854, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7623115786124051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4333585149451868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5738564265381652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1103375644925018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3893261124881666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4725598558783678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4537964679701227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06661743953783777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09026777578680253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8903783732453391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1694241179325926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.314476344453353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2292785814963339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24452842089779336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.562941649606858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2410880406793594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9140821289905043, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9714712211276423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28747637108303176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16998260026081713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2630346862404162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.023819751618740607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4680374138693451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9269527799789188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2601279432582424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7619682493555802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5261719315181184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0085796103719091, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08408278021864315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5468513389544087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6814218709964106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2664430228598091, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4590873979485998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27390666836743477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8718418558030225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.002752221168998481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2180945238104971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0287017097464264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1280382885887268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3928260543407966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.810197021794338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6425844771430389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4515506735465381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4131152551673859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5108532172872349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516474085805589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8298243440966302, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5207437008813782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9691639036144035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5059877823237962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.034717025876472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18343638650051905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3651193294319381, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4333585149451868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5170134481384014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.558504640721739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6820027241828865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6351041758926159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06661743953783777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4646169693723905, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4561739596992456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5059877823237962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3296225549025666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3161162284251289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0373983088338417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4969788972255476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0878995911072549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3651193294319381, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6503256958661261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4472840631225624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1080376888619123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22520656116349988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1962055662370643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.500709816511856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7043129559113179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8395485155037905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1267150310347507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9924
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08569405634088456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3955154658767497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6144769430799458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9759645421663636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19700096045578486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4244701302576055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6247658338663578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20722348364535667, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4009611546420428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07242005261352469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2958755361361842, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3626622453665948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.769341216856848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4815203043371339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1811578956425871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1797803525477606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5567449232612819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6252362195125399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0430066889412557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40435394511959644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7325473720115493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5712458630430073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9184413574800416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.6797018624368585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7014870699189797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.612938837737551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473143774677256, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07609460579177535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2590453458034845, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1694241179325926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0141080706058885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9888057634878965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32823649312709413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5188269451444196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.416667750857341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4314376498741819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22979270049762437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5173787385947874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24452842089779336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.562941649606858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24715511244023697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8851352430173383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09239044955611464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0763057798751767, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.579446845927822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43115393350671793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9535934285437581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.643173997574138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0460024310656932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6144769430799458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8682613847563019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.102081979821564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.797696220290688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06109006748557139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22979324691109593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6132774580954872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2293197148302837, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08496626574935398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2784066312343582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4145937805008252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7652534833101609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9741892189204697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4561739596992456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2895625436371296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9820966546111398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0023904310153671227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0609173306164035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2736533912699722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3583331165333983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3962672456857833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3651193294319381, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.797707817657284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4333585149451868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.147974453760676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23272299810868632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4725598558783678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06661743953783777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.838143669007247, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4850760407389662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7403236762769143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5101281578702457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.561591194846571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36006072961079255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7708609198995775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0332052118056445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8000640570719145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20832275305488912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45158110126812423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2110098242287486, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7691317033131014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42837939484515564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6144769430799458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24452842089779336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6627368299293889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.054572740923947274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.904337827162053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.254470324461907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3348120675694154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5910414213528656, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42771388182624637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9838642699701156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1909262770440203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8686954814845056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9376891404279952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224228965257841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1842336982755417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21889465784993967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5261719315181184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147365886003207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08408278021864315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31352254326212436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08351980566804029, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2856442840580069, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2363272564321524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.050514097691474635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4205917152015133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0169570532333747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8586741763938531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359576024931964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7488430091328653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06661743953783777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44883509671817934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8146060051666972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0938744903030686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18030473605307207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8210426110599813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0006506429093005028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8379694575347907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.483765344812756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9936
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2363272564321524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3181186945954467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.841307110207797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.339347445029033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3327883385136643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7424310157532676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.886392733870574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4343439779710479, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3154974665273595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5894640976313363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2820023421930522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23786206512046426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30532479027866316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36293837995073513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9595378080477269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5173787385947874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0332052118056445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3583331165333983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28941108300074675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1222530816722063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6002923651502754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46174381894943767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254222136550492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9550320137789794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7471334596970711, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5060888019933575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5390383918849921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3633797378097676, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24314834957848042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056513442805268564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4680374138693451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9459318034577846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2506013518332057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.461206420302147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39900663995683383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8471533507758519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9853790416530361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08782481054214963, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3855891449285849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06752554683135031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.643173997574138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9595207720922156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.876283736947776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8682613847563019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11805541347116821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9414858755845192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5261719315181184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7169244067783447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3018731177963406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09409777854509202, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6814218709964106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5338194912357322, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0979338797420393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3340293917352863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3544376751715641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38216767250944295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2061861097475752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26856557379473034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.06943928145593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3133951273169748, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1694241179325926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9867882974643438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281458100139585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07058103888257361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24452842089779336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9098543075540995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1584684961135003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6893250280298824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 9944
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2363272564321524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3639268945750159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9553043175500582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.221714521587744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0332052118056445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5732571241727686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.034874390803818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8755546464854649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5022302773264878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7952241501562585, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02876102233920458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7725906578161508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19741080348919715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07290258562741114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5321351680137023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04995241458285249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.020620334032652732, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2723039667722829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3911522553577318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5787957717722285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5467270405967268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04319808427763978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.654973841996389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1267150310347507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27346647599662977, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02876102233920458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25979456585652805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094729373150882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.851681484293381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5024277501884529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9896150112065487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5467270405967268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26704924348553727, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4939100329650935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1267150310347507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009991997269782171, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8017556019163312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3094158215316603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5523339843631129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254222136550492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2059176829074204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48608936953878734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.022480991557197107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42771388182624637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.731515405226101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19741080348919715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6672574139010712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07693553032748543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4754115098314404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0093112328129816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17581257507983383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1153013236116807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9208408157070165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.371619971254952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0473143774677256, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4649673463444136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5516652051474324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09911219220284906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.444073762890519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4760268750476282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.748318345433557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5665714784361879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5624267253229516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8762809012575834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06233742612759674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5133171592045982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4343683856107847, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.781487829084555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9498124505034266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6940745046725019, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23029328760066586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7140808654522625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2955954383033156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15440380180309493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4411369679781583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1584684961135003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24258362559688817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1321153876739327, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9954312493207121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30339790194413363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3182808860878361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3955154658767497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6144769430799458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9759645421663636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3392488400349456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4984661535019463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06661743953783777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23843183826268552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48107582852369957, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7060442709180381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19324847570622816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6258408210537675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.212332544589434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902901879197636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0261731348395427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1887519174264598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7162434088378564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8068694129315879, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32396087060235923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8146060051666972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9353788587706666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.122377066676801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6830474411329253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5059877823237962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9537251167207208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0109390036704733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03939465738222764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3096400165267765, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0807381145232298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28911638424474684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2185451343075478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254222136550492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.015499979150303655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1909281497119184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.126072546096105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47649418175336006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6573206143420464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6408618061376938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5011216518284336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12185203795935483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31969858795493733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5814556488426894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33129353903382364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14081165644798688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6081407006735298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7405704093250411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.210509951500421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8947742309539192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33542528672841954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38790606255019816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39907030318566106, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3527351822521485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.013261282691446441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2934262115243214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.177724454143674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5586261429971482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5505144685005265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5173787385947874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24452842089779336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7027086281298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9916938971777907, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.31037904893230384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2530991754023537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7534297114368405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7671982871053619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5059877823237962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17348065838477428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17092218442120008, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7825808771017408, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9107662417055692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2669662741391745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5594131564180271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28728553823969993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3651193294319381, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6985731363391459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27390666836743477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.002752221168998481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1670445934002474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7704964358594358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1280382885887268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4272417987866386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8538147289257034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34521828398740984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516474085805589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9620437080833056, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4050591591640379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.394171726882641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14655928117687383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9558540532015178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22619983243894187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5067371882199867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23435382692883688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6094729373150882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.851681484293381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05481877770139776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.297839560178679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006910071939448398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26131451984694354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.010307987696083376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516474085805589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8298243440966302, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21704564573079443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8576236199734761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.122377066676801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6754895049546724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998944361286423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7704964358594358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6144769430799458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16390141175466155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.187929422802653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5361245692166633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4009611546420428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16178242252233177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03939465738222764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3885138858056396, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3776019167705049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8185740470359666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.934580127643116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8490656264768794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.507545172286937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7605771308276177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.311276147768603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0508257548340908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25461159210999235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8620322218290343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.045052201304377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21180677508438966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9955289957483533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7981158927579257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35857372996376313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7203972650495647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0508257548340908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14436287178700688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9620437080833056, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8083958504205975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1781096221396798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07036293177214725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2761374591275869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3549664626707584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5173787385947874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6039603280704787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.562941649606858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4009611546420428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4469083612870033, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9350100863902856, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5410778163379952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4333585149451868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28747637108303176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16998260026081713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0093112328129816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03820218290426053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5261719315181184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.147365886003207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3065951547734327, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6985731363391459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27390666836743477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.996631037839306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.002752221168998481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5121497126573173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4845244608329472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.226796885668532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5117978604361475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4488802937552304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8065205214900149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6690604379172616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7179229318690816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8473499639800395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5170846857975164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0904196753111548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5059877823237962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14727623577783844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8015916879748501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4670476762220015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.336937952413192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2122124183436007, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6610054618559384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1433148459203508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8621126019823224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30021269346110663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0332052118056445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6817619892742763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6268717324678965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0125170288078653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8461072568686505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12920011989944236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254222136550492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15707464950593686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.919379925704523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12421239496710634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15425747105908771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8572056425564901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7280224455521132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.227847093757104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056513442805268564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6629580871635894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7281327415133442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9274880604208615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.71011172455741, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0308617441309602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5256956351655898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11915937289952638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7874301697787096, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6295393961652587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8957807646715285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7826748227357108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5179482058413518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8723736285917592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9335228330015704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5003843135031298, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1814486384190779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.037461340862504466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1694241179325926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49998965544452345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020037219536964135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9308814477435778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7572347808389375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5268845309680052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.562941649606858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0256180526382572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 9972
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1467706540168499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.050514097691474635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31050568781970816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.643173997574138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6671451588281005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2841541035728161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7446550496111854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5665714784361879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0332052118056445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14787412695447544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8597272771220325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2425729372668464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8530770972441745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2584546315947185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3386233067745938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8079979305998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3674186021756098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.032878259019640456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2895625436371296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9820966546111398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2955954383033156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6937219972544291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8488248311531723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14043289498674927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1584684961135003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3461067499340389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6847786447990825, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1671902679706584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.114807736037439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.934580127643116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6997918071246976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7029781304590271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4588814265454924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04362675879493011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8146060051666972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23652553172156954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6923670786669236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.122377066676801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21180677508438966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.163734938310785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7704964358594358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.593834528142376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9640658861378726, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8220573006819247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03939465738222764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04569593070672895, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18533349599046145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5028885531848786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6898773722735647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.010904875043423745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.149437561741398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40958473884127156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2189501288148992, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1036409231056865, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4333585149451868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9151911622508079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7453118894420971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1823554774642797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.133616241397113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4725598558783678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7096456094618666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06661743953783777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0508257548340908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9581178701147787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2363272564321524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.050514097691474635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5279835701370008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3955154658767497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.352867781171266, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6220542077070013, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38684544423959366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2373150447367012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.026495947950202298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4507076490586812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7190707519067849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8146060051666972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23652553172156954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21180677508438966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11876966651978371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7704964358594358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.340838418737909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.489272964136381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0332052118056445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31936738561840544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6646439451569233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9882309331590451, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346934398286344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301049118841968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06752554683135031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9535934285437581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.643173997574138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5618829313323275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9595207720922156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.187225861009673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8682613847563019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11805541347116821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9750108511392594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.988719348787299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7169244067783447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8327349286065284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1694241179325926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20821974981568445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3106834144253169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.562941649606858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7415008754123791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1815825906224515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009945602602674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6365495129310301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6847127473106547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1649475069121276, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8484282442494833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2725033779340962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7343633232756057, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6369600132513111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8111159174800447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.559094632825217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06773876974866977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23652553172156954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5184304800708974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.122377066676801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8583507202460703, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1771899536629538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.037461340862504466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24919601700494934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34273846120261287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03939465738222764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6339405010585539, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0903422238914933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4620840613332253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0593312377093052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2601279432582424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.980636788348132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5261719315181184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5567341369656442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47762390397650567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6028976432580826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6814218709964106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672373070540206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1909262770440203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056513442805268564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23655967503946446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2322261849042564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.707785777100127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2506013518332057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629092160496712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08408278021864315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9853790416530361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0110475730085589, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1694241179325926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13218151073328352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2543495688990425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12709876417480337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9137131512780314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9937398995592194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1347343075073684, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5078832183484754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1143022014652866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08348041630326264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5227605506202382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7975045352788603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.203647193780705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4021268630119594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8928827686607219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4255792556860042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.308734714597474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4553535792373187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48300531400740143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7901520067323209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7009945602602674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5717685637992539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46445625866682133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6575329819189606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7449639775186034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5143779770820868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1486288961691746, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5831258932134573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142962313461905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7514608628553114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4859716304441304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.714743015446593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5477608828731472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9454386677231273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5598466330902022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0508257548340908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17809200992148988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1169408290149416, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47012131734255663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9937587680854356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13771060293418183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6775144392538182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.054903981190114914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3583061143221036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4957967962038726, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5060888019933575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06233742612759674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1846698600883123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5731794131126309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5316329336458022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4488466282896688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2682889678576996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6018911394917565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632021048655151, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9227422915941907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.288806913575694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4333585149451868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22415631160661176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1690023067497659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7282643221390773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32977419762724164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.048818690259489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3879394690673451, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3405435432906607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27098029321485684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4725598558783678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7806233072753144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06661743953783777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3085354280177088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.955778304339834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5064149530705149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2052851147678254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5108683221079326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2260277043573774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45744133130335907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3710150553989369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3592554974541895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5173787385947874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4046999130287134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6273237920310535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3333930036264434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.894644831787711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6548391251720163, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42771388182624637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2363272564321524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.050514097691474635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27719772356590155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3955154658767497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4304361344020493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2601279432582424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9915955168332098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5261719315181184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1612809066426435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47762390397650567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487849782536588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5009422827522134, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7952241501562585, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22164632944233786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31969858795493733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2687141779524094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13667113083991456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3977221657932512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5813284730959962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7766470715062332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6226013948626115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7976894948766744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3977113460845991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1137310536267615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3473735154439041, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9442591311254792, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08590347596506898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254222136550492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.321073066515119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22888398393006795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7997110863062409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.037461340862504466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5060888019933575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24495849807620285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9471026393479325, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24011282192528838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.65161283445951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5859717709479066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4561739596992456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.604705870794498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7704964358594358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.30306064202761, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166337737851404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04313803560759144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24919601700494934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30317172957033656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03939465738222764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3651193294319381, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6985731363391459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3206236600181662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7043735919065974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1280382885887268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4272417987866386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8538147289257034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5261489463673512, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20269089190391448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.516474085805589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1694241179325926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7344305010441733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9827673895108491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2783268382898143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5736608585853025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24452842089779336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.562941649606858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.285430848234926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8017849305800602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13554253463784094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9401688873697576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148297269530155, enabled: true}
species:
  - id: 6
    best_fitness: 1.8537729687345692
    last_improved: 91
    created: 1
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9894
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.40771196434199486, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.624650459737955, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8337771516065964, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1324740196078185, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.563425299843415, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3955154658767497, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5347972171205758, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.7178651896365382, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.42130359297967523, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0456029465134646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0958148153740872, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.41177956849988595, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.1465463987912799, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7743685933337616, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3635497995517658, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.590575108082146, enabled: true}
champion:
  fitness: 1.8537729687345692
  generation: 91
  genome:
    id: 9194
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
history:
  - [0, 1.2118207835368282e-189, 1.2118207835368848e-191, 0, 0, 67, 5, 6, 20, 0]
  - [1, 1.2118207835368282e-189, 1.2118207835368848e-191, 0, 0, 120, 6, 6, 20, 0]
  - [2, 1.2118207835368282e-189, 1.2118207835368282e-191, 0, 0, 200, 8, 6, 20, 0]
  - [3, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123511e-58, 0, 319, 7, 6, 20, 0]
  - [4, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123518e-58, 0, 400, 8, 6, 20, 0]
  - [5, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123518e-58, 0, 500, 8, 6, 20, 0]
  - [6, 7.620286816054551e-57, 7.620286816054552e-59, 7.5820896491235e-58, 0, 652, 11, 6, 20, 0]
  - [7, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123514e-58, 0, 710, 9, 6, 20, 0]
  - [8, 7.620286816054551e-57, 7.620286816054552e-59, 7.582089649123514e-58, 0, 812, 11, 6, 20, 0]
  - [9, 1.7652901818808454e-33, 1.7652901818808455e-35, 1.7564415538191082e-34, 0, 909, 8, 6, 20, 0]
  - [10, 9.594885407571422e-31, 9.612538309390231e-33, 9.546629179028323e-32, 0, 1047, 9, 6, 20, 0]
  - [11, 9.594885407571422e-31, 9.630191211209039e-33, 9.546467587891734e-32, 0, 1123, 8, 6, 20, 0]
  - [12, 6.477016251717602e-18, 6.477016251718563e-20, 6.444549800394408e-19, 0, 1238, 9, 6, 20, 0]
  - [13, 6.477016251717602e-18, 6.477016251717614e-20, 6.444549800394422e-19, 0, 1322, 9, 6, 20, 0]
  - [14, 6.477016251717602e-18, 6.477017855528214e-20, 6.444549784275723e-19, 0, 1422, 9, 6, 20, 0]
  - [15, 6.477016251717602e-18, 6.477017855528214e-20, 6.444549784275723e-19, 0, 1522, 10, 6, 20, 0]
  - [16, 6.477016251717602e-18, 6.47701785552821e-20, 6.444549784275723e-19, 0, 1620, 9, 6, 20.01, 0.01]
  - [17, 6.477016251717602e-18, 6.477017870538101e-20, 6.444549784124856e-19, 0, 1722, 9, 6, 20, 0]
  - [18, 2.6712772556580402e-08, 2.671277256455794e-10, 2.6578873104003794e-09, 0, 1813, 9, 6, 20.01, 0.01]
  - [19, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 1900, 2, 6, 20, 0]
  - [20, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2000, 1, 6, 20.01, 0.01]
  - [21, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2100, 3, 6, 20, 0]
  - [22, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2200, 2, 6, 20, 0]
  - [23, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2300, 3, 6, 20, 0]
  - [24, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2400, 9, 6, 20, 0]
  - [25, 2.6712772556580402e-08, 2.673476363896044e-10, 2.657866109116454e-09, 0, 2500, 4, 6, 20, 0]
  - [26, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2600, 7, 6, 20, 0]
  - [27, 2.6712772556580402e-08, 2.6714262151427235e-10, 2.657885817441258e-09, 0, 2700, 6, 6, 20, 0]
  - [28, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2800, 10, 6, 20, 0]
  - [29, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 2900, 5, 6, 20, 0]
  - [30, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 3000, 7, 6, 20, 0]
  - [31, 2.6712772556580402e-08, 2.67127729715895e-10, 2.657887309991298e-09, 0, 3100, 4, 6, 20, 0]
  - [32, 2.6712772556580402e-08, 5.342554511316081e-10, 3.739788157921261e-09, 0, 3200, 1, 6, 20, 0]
  - [33, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 3300, 4, 6, 20, 0]
  - [34, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3400, 6, 6, 20.01, 0.01]
  - [35, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3500, 5, 6, 20.02, 0.05]
  - [36, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3600, 7, 6, 20.1, 0.1]
  - [37, 2.6712772556580402e-08, 2.967236699922412e-10, 2.6629820195763406e-09, 0, 3700, 6, 6, 19.98, 0.02]
  - [38, 2.6712772556580402e-08, 2.8192569777902264e-10, 2.660477039121016e-09, 0, 3800, 6, 6, 19.88, 0]
  - [39, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 3900, 5, 6, 20, 0]
  - [40, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4000, 5, 6, 20, 0]
  - [41, 2.6712772556580402e-08, 2.671277258356826e-10, 2.657887310381273e-09, 0, 4100, 4, 6, 20, 0]
  - [42, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4200, 3, 6, 20, 0]
  - [43, 2.6712772556580402e-08, 2.6712772589890196e-10, 2.6578873103749275e-09, 0, 4300, 6, 6, 20, 0]
  - [44, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4400, 9, 6, 20, 0]
  - [45, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4500, 1, 6, 20, 0]
  - [46, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4600, 3, 6, 20, 0]
  - [47, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4700, 6, 6, 20.01, 0.01]
  - [48, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4800, 6, 6, 20, 0]
  - [49, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 4900, 6, 6, 20, 0]
  - [50, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5000, 4, 6, 20, 0]
  - [51, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5100, 7, 6, 20, 0]
  - [52, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5200, 6, 6, 20, 0]
  - [53, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5300, 8, 6, 20, 0]
  - [54, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5400, 9, 6, 20, 0]
  - [55, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5500, 4, 6, 20, 0]
  - [56, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5600, 4, 6, 20.01, 0.01]
  - [57, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5700, 5, 6, 20, 0]
  - [58, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5800, 5, 6, 20, 0]
  - [59, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 5900, 5, 6, 20, 0]
  - [60, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6000, 6, 6, 20, 0]
  - [61, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6100, 5, 6, 20, 0]
  - [62, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6200, 3, 6, 20, 0]
  - [63, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6300, 7, 6, 20, 0]
  - [64, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6400, 8, 6, 20, 0]
  - [65, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6500, 9, 6, 20, 0]
  - [66, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6600, 7, 6, 20, 0]
  - [67, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6700, 3, 6, 20, 0]
  - [68, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6800, 4, 6, 20, 0]
  - [69, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 6900, 5, 6, 20, 0]
  - [70, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7000, 10, 6, 20, 0]
  - [71, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7100, 7, 6, 20, 0]
  - [72, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7200, 10, 6, 20, 0]
  - [73, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7300, 10, 6, 20, 0]
  - [74, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7400, 6, 6, 20, 0]
  - [75, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7500, 7, 6, 20, 0]
  - [76, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7600, 4, 6, 20, 0]
  - [77, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7700, 9, 6, 20, 0]
  - [78, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 7800, 4, 6, 20, 0]
  - [79, 2.6712772556580402e-08, 5.342554511316081e-10, 3.739788157921261e-09, 0, 7900, 6, 6, 20, 0]
  - [80, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8000, 6, 6, 20, 0]
  - [81, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8100, 7, 6, 20, 0]
  - [82, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8200, 7, 6, 20, 0]
  - [83, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8300, 2, 6, 20, 0]
  - [84, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8400, 3, 6, 20, 0]
  - [85, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8500, 10, 6, 20, 0]
  - [86, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8600, 10, 6, 20, 0]
  - [87, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8700, 9, 6, 20, 0]
  - [88, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8800, 6, 6, 20, 0]
  - [89, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 8900, 7, 6, 20, 0]
  - [90, 2.6712772556580402e-08, 2.6712772556580404e-10, 2.6578873104084006e-09, 0, 9000, 3, 6, 20, 0]
  - [91, 1.8537729687345692, 0.01853772995447342, 0.1844480814870266, 0, 9194, 6, 6, 20, 0]
  - [92, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9200, 5, 6, 20, 0]
  - [93, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9300, 3, 6, 20, 0]
  - [94, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9400, 2, 6, 20, 0]
  - [95, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9500, 5, 6, 20, 0]
  - [96, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9600, 10, 6, 20, 0]
  - [97, 1.8537729687345692, 0.018537729687345694, 0.18444808151387346, 0, 9700, 2, 6, 20, 0]
  - [98, 1.8537729687345692, 0.018537739241798176, 0.18444808055364037, 0, 9800, 2, 6, 20, 0]
# checksum fnv1a64 84d6ecd5b0bf3425
