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

rng: 2517440276316629983 16573035595623244581 586861967768496618 6876709599086094076 17487840588052754359 8770514037588190545 14159851323726028040 6553057021045442718 7151907540112456542 731412970480763183 408596534283798603 10605585181475284145 13671235357878275340 13114666751014531070 18037052613582181131 7191093184030344691 14161832326141587177 5452259914114710474 11775660650795943817 2834760297534914581 9250872394617046460 5983845549688790707 7812730167558365963 9077909024022537869 12571997692319168683 8562411661371465946 13654168351482590771 1774176377849360168 10314169100565915152 16600474723805484798 3115792869191296860 3064516901261906390 1187942525155171136 9761358876004073269 5217917971836750966 7230495957419560175 9758961964562892637 10764071672346831706 18193754588285929274 11728738453726424116 6690524641234342101 9389792432263738856 926339633528682137 18403615247467799021 17580491586237159092 10093558393656859096 3813726731500441756 3871255663351361777 6242960329463935717 7105634122910003153 4196626931177831463 10178048267837031130 15217548762998252699 2794005339152893057 11948949761424433123 14829906129431803544 4829466100197126363 2701087842661941731 15498168300831007145 9542606361060884081 6447468165619364435 2270023376263716706 8610936025667890421 17094741989030957160 6830434946314816469 15995025643788920402 16092133282535942263 15498500915469789579 1506051898068990993 185939293310880139 9979396119454736819 17440764388899010682 18075495146688444267 5281172986826731751 17566447042891202852 2328727585896684021 13949689072707243590 14523390228875768998 14683240372397342161 6483876969283365094 9817340178885444316 12173036208447613286 8242973679694878277 17863205086901811890 5797785750169087204 10385335494092642876 9688105893486541224 7581079557263389765 11837108950916042261 16269158123330409576 10638843434335142059 13823140439496987518 11132856755891974525 9816495329714989306 5089832460364033557 6231837704181952211 14500891362238061646 10395589371818461718 8531818316309529506 8432172973310098794 4568475186661929693 5587249432709607406 18259204903392204241 11239853812699260040 10638074446379673546 11461195616209772211 2744523373597837097 17229710793947730540 4862039494923835697 13195975450037700280 10284602166459600665 13367336744108069718 17226793185035926745 677386517762260788 11092217369625062542 3368954665189884550 5308101390462422061 7460734920395525010 6284265518100864368 11995717282141854575 7870985520369664225 13192220498824399042 16586718921824173568 4633167722467166867 17334818532730518544 15235406030617086481 2481286119256185071 16825155667504344385 14955545049092495811 12757961585813211100 9596220150970728667 6389290357588312012 14099708700036580033 16333533290041059169 3799996670646120342 8422604080078051251 14604645017298942277 2316351159736735572 7322650855490688303 4318967045507614363 6038198660256219510 5216312752104849790 16003938508257089640 16086453668647902530 16731351476173709569 14840222417344876154 2211164169422047132 15597102594720827687 16642545683780157950 10573087654362865292 13939027197492391458 2885867660280960908 5717885883604316416 8359191848701293354 12097615932106604865 2629991073916488787 8795070658087341578 598201734885092092 10062078610384236518 9310892866556488728 695646838794153995 20124135088931211 1101511735703495712 122559815778746218 8354576527688969782 6360946643898367057 14902242186494962103 6971111499121023978 14982024396602652188 6345489134693623817 5537080581810780900 15233112332153117561 184501903366987593 4585759701980854995 493792594050049225 12292180839259607692 13747703328149921180 9710120109486179521 15044722945067697990 2150427954641618267 14157553991684558743 10176272690100487609 2601786139638854341 15695179602007181847 10647849311116915378 10992873033908895765 7249450219012263424 18415732773674922044 8940451805167390718 5334159609570590940 10577841875936109524 18375144024610908752 306392602597840838 14896539030871109494 12229647197043402555 4890009678814424621 17421280516306321079 16249373685266506831 4904825257417908425 4218333599954027242 16139871948825993477 4211989947527009594 11696116256551823517 281241733357872978 15584938480238887911 1576086531566704647 8208953490422629716 6171363965419156527 1984642930839323621 8190453679311892210 9006482458433842821 17559526784734684960 8613839712415393771 6300503944388839020 17392027220636544122 5206114024691258487 16738978744837905009 14536876897899095402 5671372199355634205 14745565435579741251 7511123945782912142 8383199752469897837 1492845446425001755 14091896311078999418 18397713547741345461 6284712819215870373 3036936485738792277 14082766030793032504 8210573828140273292 17203564918597321649 14810468185599844590 1705372816118822120 11480105988321064426 13522798774278988619 9103284720287928879 1432350095026008724 10956897740721554161 6624020679364827868 881027765590489126 9313763324643406694 16428404326411507680 18330665762214037145 4390640448955089511 10190966336634378474 8706975984412161788 2948752899860753930 4569910046828495545 5183011094860256717 16449273692488705683 16189765706818740337 17654897192465707563 756885427930435768 3824033259703587861 12487167881382718673 18280775096981235908 1979439628049329844 2091332463441144532 4613712196858567004 15495791831967152706 7924126200579384999 2889863919539693003 370150182429088685 7063892051204292943 11026690134494289693 4368914221957556114 12261691356321716587 9939234957502781897 15559594509592186331 5580418006082436907 10875081775366804153 13784272143033662530 5199628307054457704 1568443714013028540 8243070842776827275 10853063790920589698 13976338626155063656 7716227332146481121 15703800133735737493 8899149225582845692 14541462912207735407 7101119215201268094 16224555033311688495 5462177770321999310 3555239607099376917 18023326423883542811 6583491585768400497 12713106191366935120 6463088696657044793 11044182142310918609 244769638306831141 14323301220324334915 16843366244899358885 7146711497209975081 7516810358754689550 15724549424176171896 10796036589032496175 17302935427389959449 9388560879809194312 17376006112370659972 14099850443570962065 3759503137164785835 1235922979859664435 3608640586866414573 3227557984985354413 11623439840944212030 4836587449679980777 12227801900060608685 3463403160460736359 13311900592817931777 12999173573970806904 2777240702582490540 13106890179595272277 31
next_genome_id: 10000
next_species_id: 220
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 11, 24], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 15, 32], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 7, 27], [13, 5, 29], [14, 5, 31], [15, 8, 33]]
  splits: [[0, 5, 14], [0, 7, 11], [0, 8, 10], [1, 5, 13], [1, 7, 12], [2, 5, 9], [4, 8, 15]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3830207950000697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6045696306967154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32559249864546164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030130088408319045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01112601702117788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13181579677953514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38937098524731095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7243978793530272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.476321703671325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.503393487735888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3038220298521546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9744899646963858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.44601290867830945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.195955661814165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6577946947841378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19500558766377984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362897799421162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6379406772869374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3011861329131906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012893055162770867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07173973667614625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.311524099221824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.537054135894338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25441684973824047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8418407328226011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 9903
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7494327775498202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27295571469304847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04552704393013979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4960286775172247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8680361190918353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12607338039095742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2309141668684818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2797142162862105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9915777256812912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8290798911092361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5433413736186662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6307143458815582, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.195955661814165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6577946947841378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20294004741301896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362897799421162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6387419787504727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5669623954797411, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.229830273209478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6269609849345339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.278423074725335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2711383160766504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8418407328226011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07915304383350327, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3681312226174922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38028878992882204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5348807927170296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7718880458279012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3312252075482607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4554910564925875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7972187085099565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7067457535129544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7445708736316048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12216242857802384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6397955860136828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6089168771927636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3099450562407937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25745069613803406, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024346941758031093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42597469643370506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9814123822253252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4455131241709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07653066376538252, enabled: false}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6451612060956973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.354052698664438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3154415362653362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02331666445004471, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0186411555529309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9922025817482376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.814550581080358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26480383876211083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7761368384659737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41462725351864105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5866742668209095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8751149839485532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46675285319176535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.44549502012039, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5027509119905478, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.980159109482849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.155611612653724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6577946947841378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8449282601994124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7461721544280436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18563114390559854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012893055162770867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2670846249072858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38773013814362856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5813985971725928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6752355435513457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5285989162291083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9192188523260907, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3383239104505353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17797710027896785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6442066626811158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6766379947313375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16386226264770598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9910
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8963610659079706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38028878992882204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3803144625176498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.278473058185528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6808786936457438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00567667706062016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7067457535129544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12216242857802384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7297304650616818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.770869683602313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3099450562407937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9915777256812912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024346941758031093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9814123822253252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04500076165547967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6307143458815582, enabled: false}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5122449672724836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7776444810996903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40750248423639424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359906049230616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5155510550812283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8751149839485532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46675285319176535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2973940279819607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1894174994869413, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 15, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4648540315590877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.128950544956413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6902995014838103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4823422147009788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6808786936457438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6194968797003808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5461091546490027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38791405907314963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0793497049375853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27436928397611926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38685633989064083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.653929285370355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.275726191545105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5684870485311753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1248236278052034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43568878391973326, enabled: false}
      - {innovation: 32, source: 4, target: 15, weight: 1.332674443909761, enabled: true}
      - {innovation: 33, source: 15, target: 8, weight: -0.48129498170784846, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7200299365708933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6698365519970764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1691566695689684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39250691033497476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8469676059445577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4912303161770846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3888757400398632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0360030408239762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271062572057284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.84159119168287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1525212591411842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.124203115313833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1219088386260334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6307143458815582, enabled: true}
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1597033009953943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5880105114388527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362897799421162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4154070829148633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5359843629167371, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6286583104748165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5809757156687585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.311524099221824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.537054135894338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.933130321677007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4155193982429027, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2067358297116615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5845631615815199, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8956525610725288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2949856674535746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24396276728052768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6102494623678727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4030627280391919, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7654818312136649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.097401282905187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6963713519260916, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.127313071487635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5553843033760619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7016800907640762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3768084188030012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01112601702117788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7186888732462029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.576941924887602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359906049230616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0109990946281422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7485480959829448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8059060980994388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7610220410323357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.245265181512698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24217544566983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.012958009051766028, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.720022884314448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8839806410854205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31515323682661167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7738063788498666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.94980597503459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3955706740082339, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.433538775123955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811902628116531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9265269292323326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4330689655807745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47300795707102633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46081452799445255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3375873959384532, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8839806410854205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6971442283206597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08342187134529033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26947740431375206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5751624999111131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8153665426518804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271062572057284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.433538775123955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6911292333738062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9915777256812912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9803438779037252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9109230864629403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5433413736186662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3375873959384532, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4968932779855133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3162331064534467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40174721324191776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.335829513923928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41308828297546485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01112601702117788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5427202285539625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1974567673055443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7243978793530272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9037127108029542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8894558962025653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4305444362041166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.053017093633626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362897799421162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7148743515906448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29827160813786635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3006348349996937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3662359213646191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8169767575428135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.52734173034136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0707703248056548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6808786936457438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5192067877791264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6542803425143795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38791405907314963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6236958823733687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9766364815449082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4070763544194604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5684870485311753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.690600595045541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23763281864213193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29696815468866045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3622257743184999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32559249864546164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8274906360913981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8981858292067499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0168380552136387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24396276728052768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8458581650228012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4030627280391919, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8200907337220266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.648383987373989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06527407148161046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5647159884124239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39710059065474607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.583623627985624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.701711561391706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007033047592626629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6388345170579757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.885281753274551, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.844146681565272, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5122449672724836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1553766506354535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7148743515906448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5316699025760696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2711893878881486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359906049230616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7303655060888111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6572888686177973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.268620747624043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6043484463413387, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8751149839485532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010991791622430344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7726482930203471, enabled: false}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8701482497487092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3464047458530626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0241252993857604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3420535438931799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603975512087337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26854765769359495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.002099302114775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34538615944826334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9145019960717997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8223953502562753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5056629872460943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4934913535779817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0368780617005642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1278481050639309, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7918818076664386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2710074887003393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2394679394351584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4219840405709032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1897130288217013, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2858014987480213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9677607014105037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.775616444195979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32559249864546164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5416231544802477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5427202285539625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.990299354134951, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.835675071467527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5152941384928966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.503393487735888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9037127108029542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.508801211203658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 15, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32295109111936093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5194852285664593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15738271749686783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8114144640938625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9302768875679517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8256308195524226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5667817661610048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9588264216801796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6089168771927636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1897771412559208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1525212591411842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.784901243724561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.272049080692333, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2976922327187057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: false}
      - {innovation: 32, source: 4, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35300131688086744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9677607014105037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6045696306967154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8640686933300069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030130088408319045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4065099597000674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.787589896167505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5427202285539625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4947724921713488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0309524671738124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6413998169251742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.194581140222924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.503393487735888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.593099065435855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5119870552811846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4305444362041166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04842107649139055, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6260661216706598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5685606957725096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6577946947841378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03290140567743294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138277942952216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5427202285539625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.980314872978609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38937098524731095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9562008760167562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.503393487735888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9037127108029542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8418407328226011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4305444362041166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9317852928779182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2694680795487876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16169738802049816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0351253851334046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.492622811001174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6872691960395864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.52734173034136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.128950544956413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39250691033497476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.278473058185528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6808786936457438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5461091546490027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43111919041633984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5866910688971763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9820686221257011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12373119366479646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5684870485311753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1248236278052034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5386918899435376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42786695986756623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9922025817482376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2854142421529904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26480383876211083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359906049230616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2428988901333797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.002047670480848751, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8751149839485532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46675285319176535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3082380359976735, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6431103463079624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9818728378513548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.958749433839749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3941837382647034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8402769764885865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.537054135894338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025689304885041453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8418407328226011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2994464874334253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03576964045525899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5553843033760619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030130088408319045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0067015630234595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2382488296848249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24396276728052768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01889707132383467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4030627280391919, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8059060980994388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24217544566983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.012958009051766028, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0868316079843416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8531772158372906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3657370040331217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5065040395813267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9697993695196077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9544509759805699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8325759116321907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3872169108463567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0707703248056548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7016800907640762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030130088408319045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01112601702117788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5316699025760696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1226972253644902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.022981045449643023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4375558806983353, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7961760616810576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0618974175433598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.66837367451739, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6672315386159244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4122626986337088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5199528563106206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9589648889753146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09369949985961346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1185893143333114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2659302841735094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8422398602485184, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1567680904433395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4499218048194618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03576964045525899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8978511062296115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1847162905924007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9537912098928882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8956525610725288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3849398776945735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9579139296893135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6102494623678727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9805110346903358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06527407148161046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.216647979795737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41719050935482854, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11416901821281644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13322249574441147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0376188201774097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4839664060463496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47460329870075274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.286803223192267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3848487575197357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20367152419229512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.537054135894338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6244834976858875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39710059065474607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: false}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1908350084338761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4448363391291973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36671260299866826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0473734269142534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.837132417537697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7153159972005945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8839806410854205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7148743515906448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5751624999111131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7002790957124665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271062572057284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9950455711030215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811902628116531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2112590213241452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3287732686044599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47300795707102633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3078375816213406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5433413736186662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3375873959384532, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.030988662149621968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4765434440531022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362897799421162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5588991739481037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2298249263330825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04426017037462537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.311524099221824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2421993856722915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101947974616539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5316699025760696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3075687507264002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1537372240409933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3078375816213406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1121563285825942, enabled: false}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1869531452929447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711886105639835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.446887827242021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26480383876211083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6979695655441633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3657370040331217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359906049230616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8557448784591257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4277964333730548, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5813985971725928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1283720704741684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0791189793526124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5027509119905478, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0707703248056548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8739019402561938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39475978818976953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24945925707729488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8149223646108722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5065040395813267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5626598698439578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7227100391890758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9544509759805699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2886832785117188, enabled: false}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 15, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47141172344148063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13322249574441147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7754478817469266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32559249864546164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4839664060463496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8274906360913981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1212651701598144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6962801097294545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1350722094582673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6089168771927636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.643729785211359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5936246775797482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9037127108029542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39710059065474607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.583623627985624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: false}
      - {innovation: 32, source: 4, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8889617802012104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7651911362193098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2949809230050808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.787513917605543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.011074568272966, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2994464874334253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03576964045525899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46194032283954467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1701287814101398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8956525610725288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2382488296848249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24396276728052768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2192379961133299, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.27510795931762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27273488281845165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9820686221257011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.275726191545105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.161413369525067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1248236278052034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: false}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0707703248056548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7148743515906448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10515195827319393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29827160813786635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4114617925390602, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4538836732026069, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.605829829534493, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2352898140121837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.568156854319984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1808452313272128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7148743515906448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7789910049854767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8373398302157743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7921821161811909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1235948233475526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.035759212264827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5433413736186662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6462785627672349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7987221799253272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.80229874863219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39250691033497476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5667817661610048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9878415756765206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5866910688971763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7199449128300097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.531774253713286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20521671019476637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1219088386260334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 15, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47141172344148063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13322249574441147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3622257743184999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04400066836657629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4279595026115606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8274906360913981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8981858292067499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6962801097294545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7062992648170714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0872721162435763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8501473073931118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39710059065474607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19598353715008487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: false}
      - {innovation: 32, source: 4, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9260789226612729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2577249065614897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.80229874863219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.202893133926518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.166975523314089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2382488296848249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.673536490395931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6102494623678727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1897771412559208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1525212591411842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9261641695644688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06527407148161046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1219088386260334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8978511062296115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.979533302228178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5974644371393449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2682295201446756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.576941924887602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38937098524731095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7127163110109381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7269431082437194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6211983149461132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.042224485595915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9037127108029542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9744899646963858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4305444362041166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08187918072055594, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6525147730499636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7448309791436571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44244729567460445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4739146649364739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11813677698938269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.057351007769785745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0707703248056548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711886105639835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7148743515906448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1553964318606586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0294228875433173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8373398302157743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271062572057284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20246529142950143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811902628116531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9915777256812912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9846366467476799, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.712169601541458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21213378382123538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.195955661814165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06712851296931445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6577946947841378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1701287814101398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3779312203166848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8956525610725288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07843569875677636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24774167131058772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.479241934459693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01827140645133518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5792134650117002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6153525973028484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8418407328226011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7078832810127549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6149353922015217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5348807927170296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7718880458279012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.278473058185528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9689701704239004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7972187085099565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4197883532187192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42333206537848067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12216242857802384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6397955860136828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6089168771927636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.059909817965723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4744742869314058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024346941758031093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42597469643370506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9814123822253252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4960712714849116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07653066376538252, enabled: false}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5122449672724836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9922025817482376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2719258701712334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4312941723298474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2067539444035765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3282556288889247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0673443886441576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933100313750181, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42054525734277937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7798182301755471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4229134923042405, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7572391083765022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5027509119905478, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32295109111936093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.80229874863219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39250691033497476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1897771412559208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20521671019476637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.913816636974462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.611181655223122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5122449672724836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9922025817482376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37494066027449124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9878415756765206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5866910688971763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08629433482633064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8396057868179656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5155510550812283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11245014391292918, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8751149839485532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21504511908527618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6515421642151751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21702788534234096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31140778719855433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.576941924887602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9261719425872913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7485480959829448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3336933714436223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31077935110117294, enabled: false}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5933310409206882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3084808955187127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1762648015062043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5667817661610048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09847904513430383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38791405907314963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.147882448083269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3723226628619431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1897771412559208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27102105378199526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3564161025783832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20521671019476637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.012480251673504639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 15, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47141172344148063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13322249574441147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9922025817482376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5482320191582779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9588264216801796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.305949398915501, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9757335316536042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31070316787962127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.366202018714348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9332217080779244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5098971943813817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7936416263857708, enabled: false}
      - {innovation: 32, source: 4, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.52734173034136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03591142074404777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06236155627827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.122201553988135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3971625866115734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06567278973771817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9814480603930784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3485634680083973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7161190149711032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.275726191545105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7046454459662774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: false}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6323073005547792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38028878992882204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5348807927170296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32559249864546164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.278473058185528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6821262863763069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7972187085099565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7067457535129544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42333206537848067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43031561011121966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.011612230859463057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3157151088520067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1014545790572303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2199930719650316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024346941758031093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42597469643370506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9814123822253252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5565935610248618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07653066376538252, enabled: false}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5488646430528379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1039638916048358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17577321965779313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491628495608132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3787525041950101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711886105639835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3160067047475116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27295571469304847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7422544184319328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0294228875433173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8373398302157743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271062572057284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.770869683602313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811902628116531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9915777256812912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.103420281811834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14809448854563917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5433413736186662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6307143458815582, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1939104576538173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6045696306967154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32559249864546164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6646833129077918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26480383876211083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5427202285539625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3034168328690358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5155510550812283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9612619568563505, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8751149839485532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1443050914381337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9011483854851311, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7590411048863666, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.195955661814165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6577946947841378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362897799421162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7287650609211502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5109462563450176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17896178357536374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.311524099221824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.317503709578221, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6721787827352835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8418407328226011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7157250115211287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1762648015062043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8640686933300069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2874847041376435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.010451571399341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4947724921713488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3723226628619431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.042520052015338705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2312752649343335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41754799284928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9928250109136059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4139722671147681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.353917105335806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.80229874863219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26298361797339265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.027881043825535717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5667817661610048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7741064365166946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9878415756765206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5866910688971763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1897771412559208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4913440351624512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20521671019476637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1219088386260334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2249508849841098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0707703248056548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5348807927170296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6808786936457438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.941556904987682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5316699025760696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1431766663213523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29827160813786635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4744742869314058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42597469643370506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9814123822253252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07653066376538252, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7760984774121231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1543886392591105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5364179422969668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8874144955569834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9548307254618882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10224060052588091, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7296808126854366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8751149839485532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0793304055921139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0260115659621871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38028878992882204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3043165718140592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6627222813873653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36573204141468135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7972187085099565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24396276728052768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12216242857802384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8594966440598064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.012246960505777782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3099450562407937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3338882573676791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024346941758031093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1271254700986274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18967809038577732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07653066376538252, enabled: false}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9842087165668283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.708255259887717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9508796148533825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27295571469304847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04552704393013979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5089123366097414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9672359111730157, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8108002962046466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.770869683602313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5106112105788942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0565450055424845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.094296017079196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8277947901670408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.195955661814165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17870091276367972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5181120843739145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5316699025760696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29827160813786635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7301720758167993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1772457860344379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2393908530522713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3078375816213406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.90498726070904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2804533941334908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: false}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2994464874334253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03576964045525899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46194032283954467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1701287814101398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44613810749476507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8072003575870415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0128671401968705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27613111513825567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.311524099221824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17109190556686515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2396621624887136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2283210376067859, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.719669971249905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3697867696068413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2713130455178121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.787589896167505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.874303711087473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1858450377332754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5065040395813267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7830176613958999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7666148087495506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5813985971725928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5249232207059814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9928250109136059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1986982855928106, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32295109111936093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3927675673346897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.80229874863219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39250691033497476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14586336424072022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5667817661610048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7109067886541955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9878415756765206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5866910688971763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1897771412559208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1525212591411842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2734935992180656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9766079422076875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7758012017712366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8335891305000533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5933310409206882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1222638365131505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2713130455178121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4074599639846948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5304143400242918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1339691924033935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3723226628619431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29919007627994265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.194581140222924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.290566999605625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2312752649343335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9928250109136059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43356448488494415, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4121649651497944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8354889068338077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5353610362460572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030130088408319045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2470905923816955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17333612344795518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7083837825035411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.162057894742533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359906049230616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6456972951479734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1525212591411842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8059060980994388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.40096341746307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1219088386260334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.24217544566983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.012958009051766028, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9954866040583158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298399147437808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6420419673336928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9060215756596164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30644702217619546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0868316079843416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711886105639835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3665408493911204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3657370040331217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13336756578216524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3160555601768572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9544509759805699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1499623663216978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03576964045525899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711886105639835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1701287814101398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3653208023922739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2649200485604029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3269823528055586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2382488296848249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24945925707729488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5065040395813267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6372852650684961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3852190490737772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4086436918666387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5813985971725928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9544509759805699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.195955661814165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12520646074367642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4704871706784943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.667168128417428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36369142603306026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33069011523508607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.311524099221824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.537054135894338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15323095764631042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07283172408469352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8418407328226011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3386029470929843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5122449672724836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.80229874863219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9165037696093333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5667817661610048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2886273487569837, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.017736357634277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5155510550812283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9489284007456757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46675285319176535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5027509119905478, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5933310409206882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3084808955187127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.80229874863219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8640686933300069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2713130455178121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9581996018243976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.829331640636894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5866910688971763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3723226628619431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6413998169251742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1525212591411842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.290566999605625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2312752649343335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5119870552811846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9928250109136059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5933310409206882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08959010546733781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1762648015062043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.059046818093983766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3176770989313113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24945925707729488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3657370040331217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9871311537397903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5065040395813267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6413998169251742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3564161025783832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.290566999605625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2312752649343335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9928250109136059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.677537142379662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27295571469304847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7092015460167149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.770869683602313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8943989925667657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8290798911092361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34520303022849763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5433413736186662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699929072135654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.431573614205606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05522903426069381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8978511062296115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7718880458279012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2105126286477967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7972187085099565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24396276728052768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.576941924887602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46561301575525305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9918928370381914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3099450562407937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4744742869314058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6188433293153426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9814123822253252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7349796898373193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9570176934142351, enabled: false}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9677607014105037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4930836445080624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424603773579124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030130088408319045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6193585773412751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01112601702117788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5427202285539625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1865994007622072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38937098524731095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7243978793530272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5152941384928966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3078375816213406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17961917129945426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49192301712183595, enabled: false}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44166322637256317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.711886105639835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39250691033497476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8578275917953326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5667817661610048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8373398302157743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5866910688971763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811902628116531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1525212591411842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8618722670997488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12841588042086477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6736393051381846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8978511062296115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3633764675304009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3731411716294843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.341247093301538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5686737624695186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9279212188629231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5359906049230616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6214441051753696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7485480959829448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6110320736030808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6178818229122558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1200788433879434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08187918072055594, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.195955661814165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5056861037250315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362897799421162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7319316490806238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.132199140416973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.527614665985404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.236588387140521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012893055162770867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22233964800634043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.311524099221824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9145305134338985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.537054135894338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48704059788075815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7700452618624352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0541831523736285, enabled: true}
species:
  - id: 0
    best_fitness: 0.4468452684023243
    last_improved: 41
    created: 0
    members: [9901, 9902, 9903, 9905, 9907, 9908, 9910, 9911, 9913, 9914, 9916, 9918, 9920, 9923, 9925, 9926, 9930, 9931, 9933, 9934, 9940, 9943, 9945, 9946, 9947, 9949, 9950, 9953, 9954, 9955, 9956, 9957, 9958, 9961, 9962, 9964, 9965, 9968, 9972, 9975, 9976, 9977, 9978, 9979, 9980, 9984, 9989, 9990, 9992, 9994, 9995, 9997, 9999]
    representative:
      id: 9832
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.47141172344148063, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.294375851425577, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0724650401979896, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.101049529593842, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2898431941936491, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8274906360913981, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8981858292067499, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7067457535129544, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5177515524658713, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.732897123075962, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6330186716043318, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4995299685386548, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4491702031272784, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14590306722191557, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.345001307516127, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5451197325747885, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 183
    best_fitness: 3.163450340583803e-68
    last_improved: 94
    created: 86
    members: [9900, 9921, 9938, 9941, 9942, 9951, 9959, 9966, 9971, 9988, 9998]
    representative:
      id: 9879
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8402430759203046, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3871569947151383, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17338249214616053, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9635539472581203, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9093670992339431, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5771586589559505, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.3858763096122737, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0476253188766496, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5250266580810552, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6830975491113356, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14402432395267128, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5169385311000472, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4463974265307611, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 213
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9915, 9991]
    representative:
      id: 9859
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 15, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5430957574357287, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0707703248056548, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.269959060119333, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4520843764726954, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0157743947959643, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2567700891749787, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8439448491668443, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.795968788774857, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3918430791726168, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5260864643860961, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1978131286647375, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2924998944346258, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.42097686921993804, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3535667651664036, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.090328678450736, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4354319584153069, enabled: true}
        - {innovation: 32, source: 4, target: 15, weight: 1, enabled: true}
        - {innovation: 33, source: 15, target: 8, weight: 0.43279233630222214, enabled: true}
  - id: 214
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9919, 9986, 9996]
    representative:
      id: 9851
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9424009859459359, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0133633675723586, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.44262553144459993, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8875911520685138, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.949248281276891, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2020435938381016, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.682549019714159, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6632370462866679, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7961760616810576, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5288987451015561, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.498791593341064, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2849760304864986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5259613752003378, enabled: true}
  - id: 215
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9904, 9917, 9935, 9960, 9963, 9967, 9969, 9974, 9981, 9982]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.05233788996928912, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.684800600478807, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9145806311731031, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.49391455761760716, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.572848275725256, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.04819079008058, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3371553142135602, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.14909423350848483, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8521919756445782, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.10569051679208852, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.10495190806943067, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4463974265307611, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.38689539050289345, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.03245165749512502, enabled: true}
  - id: 216
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9906, 9909, 9924, 9927, 9928, 9936, 9937, 9944, 9948, 9985, 9987]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6451612060956973, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3612690462985244, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1443137647325012, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.13952475323687225, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.354052698664438, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.613660179318197, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3046070382670871, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3154415362653362, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1532636862006479, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.084330256599123, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6168829290050764, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.02331666445004471, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4388299038919579, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9570117105133927, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1586647311102563, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.25428010069483875, enabled: true}
  - id: 217
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9912, 9922, 9952, 9970, 9993]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 15, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4648540315590877, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.128950544956413, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6902995014838103, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.4823422147009788, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6808786936457438, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6194968797003808, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.305930012191719, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5461091546490027, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.38791405907314963, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0793497049375853, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.27436928397611926, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.38685633989064083, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.653929285370355, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.275726191545105, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5684870485311753, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1248236278052034, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.43568878391973326, enabled: false}
        - {innovation: 32, source: 4, target: 15, weight: 1.332674443909761, enabled: true}
        - {innovation: 33, source: 15, target: 8, weight: -0.48129498170784846, enabled: true}
  - id: 218
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9929, 9932, 9973]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2858014987480213, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9677607014105037, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.775616444195979, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.32559249864546164, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5416231544802477, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5427202285539625, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.990299354134951, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.835675071467527, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5152941384928966, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.503393487735888, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9037127108029542, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.508801211203658, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 219
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9939, 9983]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0868316079843416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8187658645016858, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8531772158372906, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3657370040331217, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5065040395813267, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9697993695196077, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9544509759805699, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8325759116321907, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
champion:
  fitness: 0.4468452684023243
  generation: 41
  genome:
    id: 4187
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
history:
  - [0, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538415e-05, 0, 47, 3, 6, 20, 0]
  - [1, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 100, 4, 6, 20, 0]
  - [2, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 200, 3, 6, 20, 0]
  - [3, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 300, 4, 6, 20, 0]
  - [4, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 400, 10, 6, 20, 0]
  - [5, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 500, 4, 6, 20, 0]
  - [6, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 600, 2, 6, 20, 0]
  - [7, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 700, 5, 6, 20, 0]
  - [8, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 800, 7, 6, 20.01, 0.01]
  - [9, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 900, 5, 6, 20, 0]
  - [10, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1000, 4, 6, 20, 0]
  - [11, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1100, 4, 6, 20, 0]
  - [12, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1200, 5, 6, 20, 0]
  - [13, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1300, 4, 6, 20, 0]
  - [14, 0.0009462862927111997, 9.462862927112e-06, 9.415429731538418e-05, 0, 1400, 4, 6, 20, 0]
  - [15, 0.0009462862927111997, 9.46286292870299e-06, 9.415429731522407e-05, 0, 1500, 6, 6, 20, 0]
  - [16, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1600, 7, 6, 20, 0]
  - [17, 0.0009462862927111997, 9.46286292712017e-06, 9.415429731538311e-05, 0, 1700, 9, 6, 20, 0]
  - [18, 0.0009462862927111997, 1.8925725854223995e-05, 0.00013248008097956808, 0, 1800, 8, 6, 20.01, 0.01]
  - [19, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1900, 6, 6, 20, 0]
  - [20, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2000, 2, 6, 20, 0]
  - [21, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2100, 4, 6, 20, 0]
  - [22, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2200, 5, 6, 20, 0]
  - [23, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2300, 5, 6, 20, 0]
  - [24, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2400, 7, 6, 20, 0]
  - [25, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2500, 8, 6, 20, 0]
  - [26, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2600, 7, 6, 20, 0]
  - [27, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2700, 4, 6, 20, 0]
  - [28, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2800, 4, 6, 20, 0]
  - [29, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2900, 9, 6, 20, 0]
  - [30, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3000, 4, 6, 20, 0]
  - [31, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3100, 7, 6, 20, 0]
  - [32, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3200, 7, 6, 20, 0]
  - [33, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3300, 2, 6, 20, 0]
  - [34, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3400, 2, 6, 20, 0]
  - [35, 0.0009462862927111997, 9.462862927114932e-06, 9.41542973153836e-05, 0, 3500, 4, 6, 20, 0]
  - [36, 0.0009462862927111997, 9.462862927114932e-06, 9.41542973153836e-05, 0, 3600, 7, 6, 20, 0]
  - [37, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3700, 6, 6, 20, 0]
  - [38, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3800, 8, 6, 20, 0]
  - [39, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3900, 5, 6, 20, 0]
  - [40, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 4000, 8, 6, 20, 0]
  - [41, 0.4468452684023243, 0.0044779155469503555, 0.04445969147292086, 0, 4187, 9, 6, 20, 0]
  - [42, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4200, 10, 6, 20, 0]
  - [43, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4300, 7, 6, 20, 0]
  - [44, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4400, 9, 6, 20, 0]
  - [45, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4500, 6, 6, 20, 0]
  - [46, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4600, 5, 6, 20, 0]
  - [47, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4700, 2, 6, 20, 0]
  - [48, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4800, 7, 6, 20, 0]
  - [49, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4900, 7, 6, 20, 0]
  - [50, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5000, 4, 6, 20, 0]
  - [51, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5100, 10, 6, 20, 0]
  - [52, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5200, 5, 6, 20, 0]
  - [53, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5300, 10, 6, 20, 0]
  - [54, 0.4468452684023243, 0.0044684526840232455, 0.04446054283908495, 0, 5400, 6, 6, 20, 0]
  - [55, 0.4468452684023243, 0.004468452684023444, 0.04446054283908491, 0, 5500, 8, 6, 20.01, 0.01]
  - [56, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5600, 3, 6, 20, 0]
  - [57, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5700, 8, 6, 20, 0]
  - [58, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5800, 9, 6, 20.01, 0.01]
  - [59, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5900, 4, 6, 20, 0]
  - [60, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6000, 6, 6, 20, 0]
  - [61, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6100, 9, 6, 20, 0]
  - [62, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6200, 13, 6, 20, 0]
  - [63, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6300, 4, 6, 20, 0]
  - [64, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6400, 3, 6, 20, 0]
  - [65, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6500, 4, 6, 20, 0]
  - [66, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6600, 1, 6, 20, 0]
  - [67, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6700, 2, 6, 20, 0]
  - [68, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6800, 5, 6, 20, 0]
  - [69, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6900, 7, 6, 20, 0]
  - [70, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7000, 10, 6, 20, 0]
  - [71, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7100, 9, 6, 20, 0]
  - [72, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7200, 10, 6, 20.01, 0.01]
  - [73, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7300, 10, 6, 20, 0]
  - [74, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7400, 3, 6, 20, 0]
  - [75, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7500, 5, 6, 20, 0]
  - [76, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7600, 10, 6, 20, 0]
  - [77, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7700, 8, 6, 20, 0]
  - [78, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7800, 10, 6, 20, 0]
  - [79, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7900, 6, 6, 20.01, 0.01]
  - [80, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8000, 10, 6, 20, 0]
  - [81, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8100, 6, 6, 20, 0]
  - [82, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8200, 4, 6, 20, 0]
  - [83, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8300, 7, 6, 20, 0]
  - [84, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8400, 9, 6, 20, 0]
  - [85, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8500, 5, 6, 20, 0]
  - [86, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8600, 3, 6, 20, 0]
  - [87, 0.4468452684023243, 0.008936905368046486, 0.0625583375763253, 0, 8700, 4, 6, 20, 0]
  - [88, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8800, 5, 6, 20, 0]
  - [89, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8900, 6, 6, 20.01, 0.01]
  - [90, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9000, 10, 6, 20, 0]
  - [91, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9100, 8, 6, 20, 0]
  - [92, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9200, 12, 6, 20.01, 0.01]
  - [93, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9300, 10, 6, 20, 0]
  - [94, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9400, 8, 6, 20, 0]
  - [95, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9500, 12, 6, 20, 0]
  - [96, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9600, 7, 6, 20.01, 0.01]
  - [97, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9700, 5, 6, 20.02, 0.05]
  - [98, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9800, 5, 6, 20.02, 0.14]
# checksum fnv1a64 a7af2e8ee8e88ae7
