taugait_checkpoint: 1
generation: 99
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

rng: 2194190503821949196 3090659567453069014 1314274773737119352 9498038472979490677 2985945953928422290 13994396396846814549 11468893393385809794 5342054072094464165 18014001553728691151 1036482875473885684 17345492542549590665 1500239666857632863 11925873719582451206 7408264842170649296 3922224393616686062 13430766108183636956 4986809104601766088 7528251931187951851 4517582800450881917 12131033017494181363 4429954443153743494 1087764436568012487 13952007440885393852 13372274370603265208 4342599651607845758 12737535643561928817 1753095187489893355 16642529086806085690 5537462984514657966 6387036680511764066 13929190355643900305 13425595047486400374 1373378754222393163 2846299710660104761 10743137685931462133 17494364723519566636 15537298951863990085 7249861351184479527 14595565493782527955 15837380245643281507 1315780565475190752 13014349014372574114 1502250960159268152 977077316565612159 11529206478778706556 15637327660690323857 3944191273318937729 2749052798769142149 3278163746932990326 18173130284608341217 4326785546530120539 13378716162954660682 13871663604635607830 13919496197778755754 14126856099841719768 1029873872576771369 6148355345308471789 5886517784721656205 1206908658284271367 5670354332671134606 7739777361378632016 12352831283655245575 1891382415897120114 107577217768192163 18062969533512178126 10371006222102221828 2933588890035653207 14571456282670168559 15765954332604917971 13832778120738383538 17671258529887661741 11999818457563105775 15742776789474610371 17726785798957468719 5054680905691193747 11398464101661413801 14796612444957492699 4456220326213317180 8651314912053868364 18393556643006540353 1992705935832864068 6878596267423540197 8672235478944901425 15171703231497507536 17156903272655104802 17681944767786891887 12412508638595233940 6401624689958225350 15170744514204040671 11531371316495639346 15277207598556981931 1055111776223327039 7401784126220519495 12543979079943972873 6555321847513499871 6566641912407943922 4034729796377765018 915766347545894338 9291913691732874933 4054830014246572523 17943069106551106344 11652148822599633820 16835118450527033831 16829766372490384807 11160795295752474187 3574853999185926740 1012420102046410276 14717209933354506910 15249590535193682985 3373119168689120133 13505138732533268000 2703427299006939676 7363440246119484184 1208172836311672763 17748972758474429417 17084472376192782143 11073179535954157685 4616771998999696361 16901040754512461451 13587794539097678125 5996450302403792419 5014371458219511061 4226193413327041343 6685292116848295497 12411666193692192520 16088784905858255942 17849726046430527613 2703586564881700293 18437796313402145989 6381980097302990207 5080501770918624288 10824724758881532938 4622413279646032055 9619407328863053326 8296181998709835110 8790756093108737924 13773978444043513528 7215819231075746788 7488268480932878886 18281624777269910797 10898858874333834392 11310461913998394152 1454136894657209301 17464948959288418940 4914418250255934569 17214173706440268467 14295973092611075862 6388643739701005397 17257364560710165241 4918344526003862908 636401903482643151 9613743114722608519 6836636366789053824 13551241867041745637 15936827984427692479 1709096031603470049 3488884707102945148 9111682289401453310 7346072815964996659 5144591492539391673 7088395099427694353 3856856395768826841 6029729269333314007 10511863026002263446 9695841538164990509 16725004322999196272 15043334763851818904 710403327708607799 1528554048000300276 14539880898033982724 1002258749395864027 2936492303599220763 16903003827266107679 16813773895539922328 32081044835038121 18070569093777461856 14234482740240947820 888953785066619811 580102535627820545 17588394705030935708 9280953032512084837 4543348419219777470 8400848449377640840 15733105750490914269 12405323263780593063 3764721159776299048 4876082235202539808 16903742808278347519 10771841161558205542 16907584681865230193 17931725485585823146 18327172772395515767 11993992617757457165 11381342021371404825 15308741570119850801 1287623705276952060 1765071106784717823 14462701302481809622 5250406492320851602 14545263032185214283 5555498045231510883 16149996668892407171 16519394430940478972 9095593261708790934 10167352588550735536 5010948304817738999 12712064698844050202 292824967327517095 5559071572272114669 2317743058719529035 5670375210380222618 4459157750844539589 4976871631768271108 11869061489686805173 7836915752403887000 2788939503173414385 6853341727751903943 12867270803884101478 15179118641882650483 7820830306340547600 16802816652470124509 10959559328370079625 6871231645022741050 11785201934407054055 16544213063236957238 2643155329836762137 6547681418037664330 3481110891952566255 11423641624263218920 8258552154952227353 1998690764272014096 2875837983847082480 10776858462045003791 15865277474505822135 10080336421567169540 3829312304693206314 597363384560852741 1274983598335249777 14674959236022916037 13501633015320699172 15394715799565917575 355007177337956151 646204566643744400 8882168990758165325 2048272781566966256 4274034714172997509 3785873614028120185 10900573884561936191 12779427292156665642 15457303458669727065 15029140511239215356 12531807766399511681 6607474037216126999 823661505854526722 8592027135314152653 13535749977685116155 8316635102996486684 475290344513701481 7496585081302453750 7936803715736164102 1188934714571004926 18409955962549874352 9041937610655682543 7586490767718271647 9705527355985477085 10563481432139580573 8588336016998513999 4660203328105581586 1880476064643704318 16776142881019314583 2102553304234377630 238811131345426483 4137051396383489440 12813010956013165810 2829797090044682848 2660908873578410758 25953212622172374 12699060230868555181 3145637816388884948 878089565340474959 167375911801507284 5838200567834647316 5766108606889126741 5958182644870354170 3297208565900369975 831200585323233737 13893964809351035998 13733196071534666169 18177316109899121174 17271805369930459124 14862258375585686819 15715454727981502536 10086581914287832282 12579214239095156167 8745907328912450990 4161745823533654671 14960963529588645857 4293877605151527596 5015225324271747583 8059942553775520497 2205930200200716436 494993467297779629 15609288292594331679 2889991390136003632 10410493260846112556 10834290693846420880 9141304179403353703 881875276129224667 16161377991498266001 8966183745023644384 6043485273421765176 921098975072416359 98
next_genome_id: 10000
next_species_id: 7
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 10, 16], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17]]
  splits: [[1, 6, 7], [2, 6, 9], [4, 5, 8], [4, 6, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2608244181352626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44869634489667043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.417704810533766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9455039264740388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.259756747513194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42785742567324814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6721065358307996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4836310333301717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034646269427065224, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2705915123492502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.422271361162215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0756887006458213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29922561439186635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24404934210999019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6374245076627127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4412551122972803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8995104554168054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2803416320827699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3399793520550967, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4728829388694824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4393612570279294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5214824027453564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08767332277179457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.417704810533766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.227774594047956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2685028654253565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072647975853488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.182251787101847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555949109999364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5324720322640354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23071987998356044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6284551106618648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4410182059293949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1077260856760636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3299342936207446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16439703891862895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5660974283030153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.906275832451592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072647975853488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3949471357019436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7440441118536936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5600062131104282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6425262705935948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2610040549534133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6320768699576521, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5703202389914086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6421750971481435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9388574163206034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2748175345118056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07939856743377527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8685224063495975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050022627093850885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43744217604504876, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6000676506943585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7196532031404803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4836310333301717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4883773766302102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30890817460672026, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2418303981036627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5777071594827199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5828639981650556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09863496934705891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.173555668869224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.034343096679106344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5678021675091679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2607538838077272, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07831989851522136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10964901460958137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2659078730101423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.971992459431858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6035923233110707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555949109999364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1727190591900993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8372835602901216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8935141771071928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.932596808361593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4288295109446927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8712536100873306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7863668625434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.004416489537356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6438964792088537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6740916792736473, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.408415268343061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10964901460958137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8805001963890142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.355329322724766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37713847137759804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.449632978813695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3226700683163575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.507545118979051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8683126754423713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7181728445330987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3927967986725614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33568801372198176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34438227174090513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0474259920073401, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.906638666716794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7798990456659067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1759336286570388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.417092350597993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0151174343716827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.034343096679106344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40793021757671527, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24404934210999019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5402039951457409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.021969708399616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37678550384256854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41695632059025756, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.259756747513194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48315880501755776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9998903403315187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6229288824368326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.385547852568482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30890817460672026, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1640595472647829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5828639981650556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09863496934705891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3301453186457683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.070090112872355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.560008410984574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07505850536812808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.280604854259975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6197628212936632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5828639981650556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6032010448076758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3301453186457683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.070090112872355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2627941940835324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5032428601753394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.036965859448033545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9811770032367308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.613598729525521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6391584600702616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3671440458703965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38120308488283616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5703202389914086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27558709316516966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.594713280282175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8336153723964366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0899780662470975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6000676506943585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7901716260867038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.021969708399616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7773621888988386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4616244072593858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.906638666716794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1759336286570388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.268580468596599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.761099906797312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3378909976772443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.693639510807972, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30569627106637026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.383204440592297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024103043511737532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.004416489537356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6374245076627127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6000676506943585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7827766643388756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8804007559220075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555949109999364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22278983681573594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3324230053112414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3299342936207446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6615340288744165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1088708181933886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.906275832451592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21907362030376715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.614597302716476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09243888973965478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4584812308657859, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0790632874810635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27184736934799086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.868660939035143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11456047259358894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050022627093850885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0899780662470975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0345816870941116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008414857945958476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06292076220840812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.577345170261938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1158349383415054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08068096119428797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.259756747513194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4888222671632307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8585023454335938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9998903403315187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4836310333301717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9955047418203358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6699599160341225, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.408415268343061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10964901460958137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8804007559220075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.012105665927527376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18142331241049936, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.408415268343061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10964901460958137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14701708530926605, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37970500634033916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6149547539136841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8865165076876143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8883060304964724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.419819838442435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.697192294046038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9103512034204645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39824341952227427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.778829253226569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7509216605997382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9449270076842318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46537263364836884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8372835602901216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7650628251091312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4288295109446927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2534393792086087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7745550794370077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7052395718961169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4888222671632307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9998903403315187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0151174343716827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2226892475649098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40793021757671527, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3949471357019436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6174404442966999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16439703891862895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.060543275431253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04859264907460126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11833405977759376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2912234922696406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2668374806378664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1869133445591284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179341014067802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2519553147911283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.477632790330162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1248347339404416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5324720322640354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.227774594047956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.668642964927181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31897497466583036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7369561984204449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40793021757671527, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6992122358471201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.063621587472224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3226700683163575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.906638666716794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7798990456659067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.295694145833986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9723050764685564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5390445389470804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04375308610709497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05451701747922083, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3949471357019436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1422272685100017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3299342936207446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16439703891862895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.016825657261458238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.730912149757291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050022627093850885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1248347339404416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5324720322640354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.268580468596599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072647975853488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0927527150372836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8654531811031876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40793021757671527, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2723789239864336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4888222671632307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6911119426688765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.652196276196227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1998880457175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30890817460672026, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5745574224336067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4036056122742106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22626446101374903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04687061935434758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6781538381176988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8235981655844182, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4335615400872603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7827766643388756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9599560986488158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8804007559220075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8171331886571791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13972040072161632, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23259622799025767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16844095526231934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9998903403315187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4836310333301717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30890817460672026, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341193056080103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.601132446318879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5987844639755877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6000676506943585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7827766643388756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4605138009273246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8804007559220075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3845365106944293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6829480241315216, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8213453090745139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3927967986725614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1121986182784744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3201712085603674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0838817211323708, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5079033434818385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0269550464884354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3075030226328366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43200177650817567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.259756747513194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6538278245803201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2103607623621784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13436161824973414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.252562358503772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3067464153057981, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5843092782970059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710625245840824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34000541238327386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5828639981650556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.227774594047956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9745276313975944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5301103789158962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40793021757671527, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710625245840824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09818257400778868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4888222671632307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.127249926041296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03104382099035491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0819105527127204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.531341921396485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24979898854423704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.860144295873467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.318927090177292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.699141762374912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7030646447140141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.408415268343061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06095966061297342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10964901460958137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8522216430956346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072647975853488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2048431502471493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8055824552158342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04448986224414614, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9863707482447632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7373095968425094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3927967986725614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0857332553285617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6701743403064067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.408415268343061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24979898854423704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11030119891516668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072647975853488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44876889494745675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1248347339404416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5324720322640354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.034343096679106344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0927527150372836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09156813298861355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6820177674266245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9627574586718324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4264301224676332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5446512760906196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8064291700625121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710625245840824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5828639981650556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08681072167484416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.686830029376573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.808017767599357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555949109999364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8745029176889161, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.449629018221419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6843846003045567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7856750409040634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1642514657982983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3299342936207446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7827766643388756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8804007559220075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555949109999364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7798990456659067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3109374387930146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3900074018036617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6307965164723178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5189362357653469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24979898854423704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5703202389914086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5641429002207603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9388574163206034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072647975853488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8172264258009971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0927527150372836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7305922455546175, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.378241919375039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555949109999364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.507545118979051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8683126754423713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8012763607436153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3927967986725614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2620609560453384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0795715231850256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8132475961346113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7107056078558032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.934974290980904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6745131898699928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345804080642373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4605351787481028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.507545118979051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6958072214835683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5779258070836792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31897497466583036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0927527150372836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6855485570965194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0387996361931604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.508888192106233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6931402596625689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.016313641418529395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2009340955962924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7827766643388756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2833399652015114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.021969708399616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9034857493393678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6103660364610881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3949471357019436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18083603598828712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16439703891862895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.906275832451592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10417811508938915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14000126616284045, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710625245840824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8338363350664448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.747528529821663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.344961489737442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8337278282206144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5324720322640354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3515406755269264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.046480339672687665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1163373173587985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7140471679618254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0927527150372836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4373942318667169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0022188298389915206, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10430342506116985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33295120753626084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05993915853983389, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34000541238327386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08767332277179457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.261837124913023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6558867360151859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.259756747513194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5703202389914086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9388574163206034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.780601891911306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9588233013747376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1064073277255744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8294389445085697, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0899780662470975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.133496224150278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.021969708399616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9208893174252426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8879942538245125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1249420074488257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26753116686867395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3927967986725614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.689632993417439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1833191077376439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1729667457135515, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0899780662470975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.021969708399616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.126406537910333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8372835602901216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2802880982408524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25996529457889306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0023386731173374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.488490789535634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4288295109446927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8372835602901216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8683126754423713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7175541573115434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6745131898699928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5697514804095536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33568801372198176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6096927783119837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8683126754423713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3927967986725614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9205180166789779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3226700683163575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5781847922475534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8683126754423713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8543433668993237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.028199114494723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.16788008055472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07011309615796502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47717052563206996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.906638666716794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7798990456659067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.61324280088911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.712021918191922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.930895705489324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0151174343716827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2226892475649098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7734365217075472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40793021757671527, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.771108475834702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.348733069496863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12515273148694694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3949471357019436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4413801495441074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16439703891862895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.852316659414002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.906275832451592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050022627093850885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9877
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5252892203233168, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.27558709316516966, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.2910577750847345, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4288295109446927, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3935822137006064, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.386397836878514, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1397
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
history:
  - [0, 0.029542853291831494, 0.0003152500606143466, 0.0029436917120478864, 0, 21, 1, 6, 10, 0]
  - [1, 0.029542853291831494, 0.0006024661696016713, 0.0036197136447162735, 0, 100, 1, 6, 10, 0]
  - [2, 0.12098257106356328, 0.0015461474362544086, 0.012363149420241396, 0, 228, 1, 6, 10, 0]
  - [3, 1.2490754327189613, 0.013700580037825245, 0.12474195885049763, 0, 389, 1, 6, 10, 0]
  - [4, 1.2490754327189613, 0.01250235766618695, 0.12428032379565342, 0, 400, 1, 6, 10, 0]
  - [5, 1.2490754327189613, 0.012500556039078443, 0.12428048921779966, 0, 500, 1, 6, 10, 0]
  - [6, 1.2490754327189613, 0.012982780564554344, 0.12427605715065891, 0, 600, 1, 6, 10, 0]
  - [7, 8.485428297688006, 0.0981518237083308, 0.8520882809085139, 0, 749, 1, 6, 10.01, 0.01]
  - [8, 8.485428297688006, 0.09018730419818585, 0.8453713925005627, 0, 800, 1, 6, 10, 0]
  - [9, 9.451315468066602, 0.18290510347093603, 1.2571597236344354, 0, 901, 1, 6, 10, 0]
  - [10, 9.451315468066602, 0.10797835822511923, 0.9421316606003421, 0, 1000, 2, 6, 10, 0]
  - [11, 9.451315468066602, 0.09606001613047083, 0.9403191034050131, 0, 1100, 1, 6, 10, 0]
  - [12, 9.451315468066602, 0.212249658851507, 1.2747374873896355, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 0.46729371084258764, 1.8469144290256028, 0, 1397, 1, 6, 10, 0]
  - [14, 10, 0.2810603480291063, 1.3537102179839182, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.3225348174056803, 1.2399612798997168, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.5740511970766081, 1.538221004791402, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.6138479591637277, 1.7626497029344548, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.6182463021138919, 1.9741020215127638, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.7344352433676852, 1.9942008800638582, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.48807301955192195, 1.6684097740408739, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.5442152668486875, 1.623998002123335, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.8634908373550815, 1.9875209380093948, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5537125614105572, 1.8330781016466344, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.31340076106589015, 1.3450302289695384, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.67610691550551, 1.7147235883920657, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.891167562030742, 1.8984101376803018, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 1.0845811604925117, 2.277767119066841, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 1.1606360608818604, 2.4639715353406766, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 1.4165196167506224, 2.4594600107851585, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.1197118528181642, 2.1683661138791748, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.1708904976059697, 2.200174354314408, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.8823552061143509, 2.0138203078852808, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.1657438130169178, 2.1177531336066426, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 1.106537637119478, 2.2656673507700797, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 1.1152400225342747, 2.3546380312019513, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 1.1687024337366099, 2.2351495296280337, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 1.3303368400855156, 2.3940917979554244, 0, 3700, 1, 6, 10.01, 0.01]
  - [38, 10, 0.7994497766871537, 2.005238127159336, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.9904547648161345, 2.2918119239549894, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.140104761475051, 2.467527135246632, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.2173298527276144, 2.367401099956478, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.4131472005333077, 2.4835193955472326, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.5292925344254238, 2.711863529130931, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.3815922465949455, 2.3913782971806623, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.6991460421701592, 3.0887611848809513, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.3171428876425815, 2.7116380775775717, 0, 4600, 1, 6, 10.01, 0.01]
  - [47, 10, 1.1888705571226204, 2.527979725091537, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.1737660442103313, 2.390547458888853, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.2050347755563755, 2.3635570751750943, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 1.2290408748227777, 2.5636266743085008, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.0091521388045777, 1.9752304002413401, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 1.1798670347212765, 2.2926308464367993, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.3311251242380369, 2.6116158939467113, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.5147768402823922, 2.764055416388114, 0, 5400, 1, 6, 10.01, 0.01]
  - [55, 10, 1.7455865131728567, 2.94472402483226, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.430940714811712, 2.766285461711785, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.4391828566512412, 2.7412122972542208, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.6985440580172888, 2.632463415783919, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.5932028822262732, 2.673397792710717, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.439364761033615, 2.5436664412695364, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 1.290418482067757, 2.5070095934849577, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 1.739842355463533, 3.012312614661902, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 1.338617037714276, 2.5933770897786523, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 1.4487985263714507, 2.8434706617588428, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 1.0966251429812328, 2.236023295837514, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 1.5842379175929002, 2.6030934251846, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.213769111629357, 2.296824494052899, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.123572211763466, 2.2565216165592985, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.6792932131828378, 2.8087798336642686, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.331455582876395, 2.519163425017603, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.1155649539490824, 2.1651937374894343, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.154978346464776, 2.5722756145799157, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 1.559815139481598, 2.6639833177161165, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 1.6167730410675842, 2.8584408673409594, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.7309150145664955, 3.0210908550402906, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 1.5084592963913568, 2.712107656679987, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.4123612411040498, 2.885344650778005, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 0.8941149679806489, 2.160423103683513, 0, 7800, 1, 6, 10.01, 0.01]
  - [79, 10, 1.0079301798205422, 2.3422858278058047, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 1.4581428963388807, 2.910764722248289, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 1.2907199204670505, 2.54148823971442, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 1.1407118800335265, 2.4941392186394995, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 1.2771698458649914, 2.4500535757655246, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.423174657120987, 2.504059594585739, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.6112441067027665, 2.6745092107176016, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.5830789240367042, 2.8997416545155836, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 1.4124996048555456, 2.788492556879006, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.5544833317287987, 2.845719355568299, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 1.7634863120580826, 2.904047438479928, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.2496911025291386, 2.2928281399753003, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.0918286771391168, 2.297943826965304, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.3511354805391267, 2.214680290584829, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.2519857519542454, 2.4248336984526424, 0, 9300, 1, 6, 10.01, 0.01]
  - [94, 10, 1.1621074435464502, 2.356860690417936, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 1.272101360727886, 2.2149626680040795, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 1.1787080070568647, 2.4254179697209284, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 1.2119979814299986, 2.4987288882857754, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 1.8261461984280627, 2.7716239799447595, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 6924fb079a4d4026
