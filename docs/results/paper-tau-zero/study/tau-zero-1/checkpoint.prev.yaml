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

rng: 7956574738849800388 10876293714995908102 1204524220331510122 13972335474526477467 15707388468488495835 3670403106836386764 6642395124490329091 6578060206551098746 8736539408982132310 12250342916267309651 15792444477367439823 12423885755392407071 7751488398325109918 17457197098013372901 17921775544254193954 10564136271515757862 4136098620395390897 9696566383189515583 4977042547164881960 16536365696775269854 17767160952554420748 7880185219478440273 14643388949398030675 4131407016267158858 3004825781700857231 18131284332914848252 1250118952224133458 4076082833750610724 2378447160352663454 3054984106702420330 2806048924843836532 8824314872290742771 11247924491312999587 2936474827163940811 11859923227113011257 7879310745951443266 766212182696216020 3468667110279468701 8454411346804912407 2391154057013854528 7412483276563692895 2498686970315712807 11681277944884423240 14295395051786448305 9028610107146693398 419858297380070249 3146600473574095287 9122401373536035050 13681600704730410897 4021080331521698251 13292609909463236150 15810660100329560558 679030233020186766 15637953078962352319 9743569140518251946 16027627100879841983 16059201210640192700 10515450224575825139 13507605374565712269 7672932683432655761 15679666736443228483 9547771690294692654 12343677334734777818 10538198391731151330 15596887502842853641 1587813033817301670 16887585516471214543 10973247881042689683 11306344596375472281 18252031792262733745 16423362379439422476 15928449182232598330 5107062650600554229 18168925726969788442 664617626531217079 7534903436304738268 18181659931803374838 14947818174792968577 5327421477155303317 5345065061236722226 10765024591432524071 1821340067556976860 13390176843822979030 1971513795307936585 14054940911718849334 8161390733451593972 15422762347615697824 11123433127644598800 5043523898338032129 7374819132519339156 8605538118232519534 14327829367190943066 17292877820602739497 9557296645491312147 7541921938785658839 10180292432147904506 16874115341179701923 5376721965666606181 6030481110137735163 5422079901462587990 2855248005972923906 10354427017437231544 1799939639326212234 7408310262197493362 9197560951514508824 268610174157152436 10945013184684287341 15654632183227893203 11166530168930636593 14914375700334553915 13847723425311059245 6174645529401162544 9156086306789523931 467449485625128509 9862423508969708708 7509962042489608564 13463236811860823915 10511255018573002834 5758779279564651881 14168418178640867681 9888208271484161121 3406075728644572860 7459157596610083348 15583179178921270835 1405034834874620245 15976090438835807718 14575333128277880990 6559033480729001819 15283381786094448399 13464676933826358957 9808783641504187176 15270165442567940847 17582983020123773755 9567348348079583608 4187351948880807176 16923326469589491572 13720787892085112405 675679905563634991 3209538934142331875 15031256233853514449 4397098733121115931 1845882377804437975 1830612216131754914 15831950850866885565 13707672748318635099 3416412342797880876 7257814567632136339 15062477948235657186 188832241079770064 15492094690245628083 1469393650522485044 13625923875090140839 5203219772129659336 12315144265009994177 6465819466304339186 10748792788598004687 3827979222456898298 18109628215060574776 16353421713030949631 11931479969581113898 5486959769538701474 7774230021441966855 6794881629459027331 384653417916337810 4435068876798784867 13040910050973486036 15569761957768582964 1009132960715815108 15733237530788840197 4898907961043256384 5851329449327894834 4260287392798367878 1330110310928382054 5354902493453068772 12342029000580482072 11135568604056560244 15781335023263469762 15987519903014737984 4653056110793073948 4616861664200729923 14804703404766665732 2748598516320233108 2612245424328073245 4037460031437997581 16097997102572581719 15434599908271023191 5421620639654431865 11075683851210813420 13260557135480311769 2142255545837688249 8317304051527041153 11427331204917061303 145413042286761418 7005788579927690720 4611155911578786545 14525226809496357628 2043442584221039621 6827312723863604610 9300116105387776239 16049298373035147144 12200162490785160458 12339353252627677761 15994321552549281675 15889535676960879937 8676172753959871094 5787545084071639548 7780153731397031736 11710643292254519969 8070801318399306375 1812937467219766881 8096370064173122590 10645567288564931576 7475695626541830091 7856559578442292040 13732636633624784634 6308578571026389963 4285449326492629089 2613945572951515201 764028843310742242 9845767707269431759 6416794885322570914 6716936609835066399 847539847547954964 12930839891773384846 4678346471245487483 10904952739826255467 7658665259009410903 6278360470951497315 3176907608089780852 1400238571005049221 2659626130716633344 14588950506546435185 10463788148639621353 9783927797181535216 1874990242885117318 1809467812727615699 2038665486662783743 5006727963917159148 14550748566609233804 6555110990877668014 575684396467335460 17903767413195081588 13662268666753836735 6850632519812234167 11451763244781619864 6577763171205900393 18387749507276344821 12366697150073569621 18381374612046446904 12677886940720286043 6257942224211505131 6986801695477326088 6981529026025947464 8062327453844565297 15749941261317154735 12176633350235431859 7324997274244322777 14850097982546882351 13109901315516758097 7200845526150504562 14376370755206324619 17246632912887653793 5816554242732623801 994849126943997467 10743723971007332852 16324229155714687252 13244133544468519950 6965443397250708159 11212610854488934816 6487326695499953327 7254545917703098218 10952729442161355426 12040284137165034179 13944619543663276201 9206576438326044314 753934588302078362 9510729135845756946 16347015111191482669 16195896232041670454 10745228461732899435 14868294316298109036 12911911372366434205 13397004865095397417 16848244206599440202 9963771911714430380 10650337726902457483 6322004685328483822 14321423458335184275 17553181599457953158 11476014706683403009 8756784725852446795 1007537708808562531 15665222024962144081 5173762411204383365 17773269095889159289 6528155300781003571 16106376938898398387 16247031017034167600 16084879201900105992 3739670621003933188 4458455438554635309 8611532664141905864 11809574912856895370 4898732266494964439 3843802243100415357 5037257427906525040 12217415477544263803 16306135624739463729 520612158281077539 10534574611931444459 17205275135765266302 17828788337298934701 168
next_genome_id: 10000
next_species_id: 161
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 13, 28], [9, 8, 21], [10, 7, 23], [11, 8, 25], [12, 7, 27], [13, 6, 29], [14, 6, 31]]
  splits: [[0, 8, 11], [1, 7, 10], [3, 6, 14], [3, 7, 12], [4, 6, 13], [4, 8, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17407234247927472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7995314479812993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7157061735818364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09703650407308102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25702928657692603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4076003852101782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5596532588342973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13777150022801643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.005707889775248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6901588123020477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9773056976194332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1186214077741885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14051660790482165, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1973183015608434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9488509490975106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.745124478998755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37834261749151565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4792542396454365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26711705353610365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7816683031111735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9636915995751179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0857425188230736, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1973183015608434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7064378713823867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2269271325971607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0995096855073106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2673430241484051, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5299041602607364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09549485596808877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06275406242061929, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0857425188230736, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25071774020548493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7064378713823867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13777150022801643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25071774020548493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7064378713823867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7157061735818364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34766796003771117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5596532588342973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09891585503160538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.760486050875783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.188707631398498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8371362761279544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0857425188230736, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6289747553575096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5967018658291503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5208370602938247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8155542688528324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5063026482470541, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.005707889775248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2909862069831888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3421059440458856, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14051660790482165, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.00621969329721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7157061735818364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6614063229785581, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0353793317436828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.015662232301486723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.570135688511155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1353646717316828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5004242658957013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2413963808663868, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5566776007067509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.257416885165381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.582025404210061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2909862069831888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1973183015608434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7157061735818364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18285677849818527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3011393404267746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.504194656606733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7816683031111735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5582001243534804, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17847828760585982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.136335821383184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7500158350938828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5984732217953495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.269116690534657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9002475671396817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7712359402130382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7410234854913035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3172143102468522, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839902320321006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2516469022496315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4462868890388683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2553227107433276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8296014386150243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.005707889775248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.6373094698604915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012761689944944202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9473068705852067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.670461626901968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18659094887935143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.020595361828377845, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4629478146134983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4225082639739908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7064378713823867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7157061735818364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021844815901702716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5232962354360688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1729480825191001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7673653438758782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8685018861917646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5596532588342973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4248091417281118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8178895358199361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.698832995135359, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17407234247927472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1973183015608434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8590009452465717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7064378713823867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.467289795027603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18285677849818527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7718171210733611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.560126241879962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.630911500331805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5596532588342973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5911633565863581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.512825605355564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.456563173384404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9749001246064055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376630624438537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36086507149789315, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2198819197895667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5217568204320455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6645042719967779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03542784659568535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5439164350512251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008252535048348553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7156871984857474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0015914514318897677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7410903798518017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07243023254077385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9079921214965854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0727851619364268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3251576739875306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.821284505272438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6061956672058273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13771492612295994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6768292634859044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8676119777142858, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.329178428556078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4674796671660045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8058742708581472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3871604243595128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07243023254077385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9079921214965854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0727851619364268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2117661487537112, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.821284505272438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1510951789491697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33930093239956216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5032291504773901, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3548773060971553, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5270933713457703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2198819197895667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0886527180318357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0727851619364268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3251576739875306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1626192130716424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.972651488516249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8191414905696022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24981207965871066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8300831628894292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8676119777142858, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.264286988590353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8058742708581472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8137515579535873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07243023254077385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9079921214965854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.130567809899523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10448758893354601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.821284505272438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.027144453469401864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1502569294930598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008252535048348553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8676119777142858, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43846845317417027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8412158141340277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.723890836328909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3912908322507211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9133416621307172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12712202771241254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7054487738814391, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.102029066070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.470587494741884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.684059759667917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8651766272064911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7325966299338096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2277611156016848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6110149072249971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3462648243352921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6212186319670674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5395208539159618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0938568706669774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0188052309555298, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28309556121123225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11015985286647936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6773836354241345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07598260137878082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8953902373204146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01593821415239216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5960114321383507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12050979831350311, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5333847190382435, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1463117435054996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09639057659232253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.75994943194194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.895757708135989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5809265379563473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2560160208745458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5380606762291875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6765711389908462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502250455255874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7726925371811998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8739219178525915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.048695108783423396, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46297239191858885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03538988100004464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.377854704625967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8700388498832434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9351013965114991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.368594362709982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40999845283423497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7734321078844921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3759516975073058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27819330861684544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5600083394124318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5103698766354536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9521817876181291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43426706236780277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.753261847222289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46088887722455363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.929094934627594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.455452095682206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.542201243812949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7163682873503032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7817768320495502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1531571737762943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1579600350930242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0210421329850694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33910488288831087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6180291493640538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.656427797352624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8659072516305434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6159574269088117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.051730913920715715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1191633338672506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07752797953161816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.631301614926154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5715986655464849, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9129317381307067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5475023334206759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3239920315211477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3212300699209534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.32549462077557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.225046625326597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6103416040733458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.019440588780109014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.45031725242139325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18460270147937452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04228578273507426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3304725948562769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1371852815401646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10657774320651847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.653341152565037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.663378002425123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.361310223249902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.305353969045408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12583538199587485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5607077872185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7211452868134016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5021672829095203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17720283413173046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7478054219081964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1844721261336715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690872696761053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2047182611203755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9936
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0180222939077836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21342345070082158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2511835710550341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52034711429543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.068870671475077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6045889752655317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4020732893519751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8273970434837716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32124548730786096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10215150892647584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5296442746393246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6687598807372185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28337892625294075, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8580339351391251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04775466494756475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10286200733634132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5098946047366624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.4160253772722093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8010747623163677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14191915590122223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09752542571456446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0872012873638957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8889475122500545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39359702765493954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5620257639512858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2848082428877565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4972216496639275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6702063274724716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.066353984840532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3281541788616624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47917644794043746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5006271346771833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16508770733194578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42547265890767183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8598038999887305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0949251048375244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.637851247778071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5821222972756999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.522337841658166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12456081137987565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6370651083935328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.012700747470817175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25330611031682726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09641080595736037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2817745976121373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.446501319527431, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.015606232124409, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0706495351328057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5362144711527345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.063489210765892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3063607696242148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6648215404949656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4820026123991268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.289142535322713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.395270389778625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09942004724785936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.058563600220216, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4027052764752678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3092774792498492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6861329306921126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2651944552691903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5476137412382655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6860545670723273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.016483699870117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.220259423118752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0242504563017394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24092009709785095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.882569166980157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0255900688909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8761060071359805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45159994764693756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4008305531541168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.566840447150248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7273340810584646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5984991660578762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44390368265038155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13794399938476415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4126082606459684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2457619160056823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3200270342429814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45159994764693756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.700593308181369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37038991318701275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4008305531541168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.566840447150248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7489434385581017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5984991660578762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7504415629296097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40743637186469334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2457619160056823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3200270342429814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27082622597972583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2864882420767725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4008305531541168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8796441079705661, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7901852478038343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4044253726927258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5847008676191859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0255900688909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2081479639422252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7563254583175274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.230149873851682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0852752882697831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7876339122107304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7100142246703436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8354508223213957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08011166448944573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6160131368005943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6913192416359824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1386821835909253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4758426667718967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24347635042797733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.216447669615296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7646640733700434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40743637186469334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0294959455500763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.230149873851682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3200270342429814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27082622597972583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5291697478331474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7154995910725876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2864882420767725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7697197023527667, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5596079159046596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7901852478038343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4044253726927258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.535060783441718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14500099139763659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7563254583175274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4222647732837508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0852752882697831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7283809569804042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08011166448944573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38748813100423973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3111488015284927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4758426667718967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6325554518920313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8203546647881196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.172357950332098, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4044253726927258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8669256767801357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.535060783441718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48091476532572147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8052544427516857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7563254583175274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.230149873851682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0852752882697831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.30053383835609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7100142246703436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7246600283604937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21374603138595988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.570584389056237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4758426667718967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0123140313179926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8203546647881196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4044253726927258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6624511376244886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1253731912102642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9018882715705272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4804228468244285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7212810216106256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.357746525077343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7100142246703436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22993764759123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48908957184088986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15764482934218732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6913192416359824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4758426667718967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5511019033452076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6585297105521714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04347465484698332, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4395123486597745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0371612409726088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.860577513652779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7634474281947515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.046375926635341846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4492476716178585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6110181990240571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5422473403779349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0371612409726088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48665519726638995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1801649948601303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0535412525797434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.046375926635341846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.930712956158213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9836883056797103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610347185732755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5368595127470357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0371612409726088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.031571612146254424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5184435490534223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.860577513652779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7634474281947515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.046375926635341846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1181272240171776, enabled: true}
  - id: 9957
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4492476716178585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1331778485026338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2745563494234473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7073312023302436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1442571609739098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6564565089437944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7815941119906215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6895194209067823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.446693786655369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7559948232111218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7759245611142496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7443309854986204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.43774494031378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4492476716178585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00330483802836562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463636919779293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08973751607137742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.931100956093145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.309656060424225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9810845392005985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8489952808881853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.860577513652779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7634474281947515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36591689271214467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6100195540783294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35747809906543215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0395904110305025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4395123486597745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7815941119906215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17673649597765362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46288158253136946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.446693786655369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4386361174510086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6071878056809082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.108730029244342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9471486070640982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2745563494234473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6564565089437944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7815941119906215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39963053613571453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7676596726047178, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44666330337004045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2650001271315079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3962793215902998, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.086026983782609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2129238138287297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5080359875532114, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4492476716178585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00330483802836562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7344656073969249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03051351692079793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03150891053717153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31542783106488936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3461961877463111, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6895194209067823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.107555249177463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5693588265484166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.5029630736048305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30103844826679205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19439865338742984, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9259873921454906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8476830010366901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.059441059753206835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7940849365439064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12235790948708275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2245590313833447, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11040734753119241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.761254787093087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6591001144472635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.766657025416266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1825118299444846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7740900361721077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4052962364729595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8124354096673678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.28996125395221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8669357652988187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1030178081488695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24913952405377882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3497473165229863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.73764440948123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.052009312361575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1535168038512031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20941965243981642, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4345384415470626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4499794104806796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5614886438348681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6831326173414722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0015313023166060868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7340700756601349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17842939835921323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5062337953014596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0861949387571244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0859834035491898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.514722537858262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0850084934954281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.35844641155164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.171194034387467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5980397994543463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4522944679746401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6437322198694317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5060919068459238, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5766945003747221, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27889440786766273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8787332086127637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13371152379835605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.0888912014673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4549919003547487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7886676570648266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1681316624578697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22466168622940375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0020051508466682744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3995877285753378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1529637059496034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6149842246960024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1840194121035885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3831554709211025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9402383931222291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.212581144485672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3201143748857564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17646573041871402, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2622312669821784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2164526987392548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8062692958897875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7749585546383391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.560113322903864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0778285281745148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.603608188606915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.86644387124289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1193573339020984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4599832757693716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5913894484064843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10987917628013055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6429522617714953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00826162371458683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9543288195093657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7184474413588525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6964024272197975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34311212844238803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2963889340549328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.885380926436343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4790844616000768, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.302848734983451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6535691589176087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6037159522248817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4706997520117568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9375412913271273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7876902745099164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6187915101503232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.887373499525603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43774439335901627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9243874648987167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.678573317127921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35258739596038524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4751367016271741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15517331180211713, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7767678515967329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13982480066467956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22638840627450305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.586212194995093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3662507460677418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4643054208014483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06190749349669136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8388541910720488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17727897601171655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1327927701481233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3442768266986674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.651429029675137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39317895199222147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36772413662179904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09038702568926671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4631051485269047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30103844826679205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9646452199263271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.012187525443195762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09683643289011884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2561585667521126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0649027625393779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7952565998630292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3720048101318616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2765453053212816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035168832846601994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0285358701132903, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6158306085894756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1364756352742604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2029676618417713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8987916130295712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.471866963756375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.841829391564983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6636461605005639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.464421503083336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6813066810889514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9785344419632835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1828931587264877, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7806671175079158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1433207302254886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48710066879466896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.857098980782804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4286180749479847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2128917140218466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0094810228375668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.3628012918335854, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9251537550735383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9025257264834974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8095913790194499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4793733676527059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1856985651283671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49940728735601303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4858165165996543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030956328424230073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.859261490540671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.513067947106037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1281010728195688, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.743664026494177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.419146959062794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1089669946463325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22507539579578917, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.025330786495263213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09110295365103593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2020778849864198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2867234023402196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47728192466703956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8748969751378595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4693102577528908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8595830853620754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5135854713394747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6015284224623711, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1291915518277291, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4097710036961242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3696714208948557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03685184148945017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.551432318596345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7048174412106779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.526949230571985, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3867328100587604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4091779045087818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4148788615181908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6117403203811784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6982589781243044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07242118555759647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5816650934677448, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0495245308298413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6614325655693182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16541268243423635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0369046194287626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.883506143735501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8062859425528609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1330206604154203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4184549875489696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6193835270972654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.26149157937388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9255041475633865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.339301152524238, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.192444420918504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.540574583917874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0410772346732005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.081498030935569, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12745060823916465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09290796796715717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7882647317754823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8596654891163376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1752706636391394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10373057393741303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9402613892225022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9936374490895882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.616308703850442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.771347628388628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8999400600012821, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2010924370561589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6514550147382524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8929681934889748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10373057393741303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7848571470396666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07033914090982818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9648915813955512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3645738203491764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4914251120009534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1440707223922203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.238288357777171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1378837461492064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21796296185704156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9936374490895882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4220009788647179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07757811894926978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10208666193189998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12395102995313301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.640891746817712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.232223097881024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1440707223922203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5068858394641396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6202234795879897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.687982198527969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10373057393741303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10991237833249567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8896961120694182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4220009788647179, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7989365993321395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.179069124922767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3869134727879964, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1440707223922203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.656134082488675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10373057393741303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4375500396236539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408843015623551, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9936374490895882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9598853532910776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.98619560717841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8104255361973647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0189878510502806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
species:
  - id: 87
    best_fitness: 10
    last_improved: 76
    created: 65
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913]
    representative:
      id: 9807
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1973183015608434, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0942845380446045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7649953193060057, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.7157061735818364, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.011899131576396962, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.18285677849818527, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6725740125788922, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4792542396454365, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0966677481866967, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5489262506446229, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.26711705353610365, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.440669052759903, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.4145866491916177, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1533787778816505, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.37926767473279677, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.9765786019372085, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7816683031111735, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.30463785572627233, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.207846107394195, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0857425188230736, enabled: true}
  - id: 115
    best_fitness: 10
    last_improved: 93
    created: 78
    members: [9914, 9916, 9917, 9918, 9919]
    representative:
      id: 9836
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6511124116857223, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9941952609480658, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5896757999000762, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5318740320585794, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9191038534362109, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5834580478641125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5217568204320455, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.49883236535778286, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1984468767989543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.03542784659568535, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5407588234190523, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5439164350512251, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2340914929299533, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.008252535048348553, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.41072625857882006, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6926192660300439, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9284360634205209, enabled: true}
  - id: 137
    best_fitness: 10
    last_improved: 86
    created: 86
    members: [9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9954, 9957, 9959, 9960, 9962, 9963, 9964, 9965, 9967, 9968, 9969, 9970, 9972, 9974, 9975, 9976, 9977, 9978, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8053718012306634, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.0321572236301898, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4487400006452464, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9699531216413004, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8339375941573779, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.557507969523995, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3859758707529415, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.29349042232343026, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.614575165705886, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9598288743260088, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.12421265468954273, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.11100790982756059, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.0296814383495985, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7503727251467052, enabled: true}
  - id: 143
    best_fitness: 10
    last_improved: 89
    created: 89
    members: [9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953]
    representative:
      id: 9874
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.429280252056075, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.1506906868164366, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4257938016754397, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.16599721132715245, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5156353544863894, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8628694194708646, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0326601095607255, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.487302915420194, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.150934353585367, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8484895282449044, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.45159994764693756, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.486426146167025, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37774817654712867, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.06744013487906392, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.0925719082001364, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8895152827034627, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.566840447150248, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0556857851365842, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7273340810584646, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.2350562334451793, enabled: true}
  - id: 149
    best_fitness: 10
    last_improved: 94
    created: 94
    members: [9955, 9961, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4492476716178585, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.19532873268515893, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9901528393297744, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05349107838177429, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2878197305006199, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.102265634473017, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4485872189030387, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4070519694608865, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.48665519726638995, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.378105046112543, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5726771868748721, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.30103844826679205, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6312543597162301, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 156
    best_fitness: 0.8483851753373537
    last_improved: 97
    created: 97
    members: [9979]
    representative:
      id: 9897
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7767678515967329, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13982480066467956, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.22638840627450305, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.586212194995093, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3662507460677418, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4643054208014483, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.06190749349669136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8388541910720488, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.17727897601171655, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1327927701481233, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.16343193750188897, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.458045673486325, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.39317895199222147, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.36772413662179904, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.09038702568926671, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4631051485269047, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.30103844826679205, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9646452199263271, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 98
    created: 98
    members: [9956, 9958, 9973]
    representative:
      id: 9856
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9391014502215882, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.626198422373188, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8088838220860783, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2701156186227487, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1066999087293464, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1453220447927337, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5138726135699674, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.092208473703009, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.393806579938288, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.09089285770972022, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9106660753443923, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.4302873012457686, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9955578546919419, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2401147546110878, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8907221133139485, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5412343573930382, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1686570519879678, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 158
    best_fitness: 3.4644924454627195
    last_improved: 98
    created: 98
    members: [9966]
    representative:
      id: 9885
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6670346725608183, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9485968570292188, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41791553339846244, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0745795899909387, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.03343810684150318, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0623371334482115, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.14018072218068323, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3430745345258407, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5422473403779349, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7401165993134273, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7304067959774437, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.32395365998970005, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.48665519726638995, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4012297161148259, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.535585888828771, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.378105046112543, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9331015283428474, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9195301575866056, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.25514373762562603, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9109917174113389, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9915]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.239670725675159, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.043385817230035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8443415374144352, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5787887485107615, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19773716120175455, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.845332196574111, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5679753288581412, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.995276686057345, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.486494161265628, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9865772654547539, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3606409955967833, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 5.581727033235772, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.1440648445459245, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6248335837224216, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.21019605286548426, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7086517765565437, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.497864100287109, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0368630885665517, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.004987661353522854, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4800078871356175, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9971]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.36451853581169047, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1840194121035885, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3831554709211025, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.945773328300541, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02609963390858823, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21055546070118075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6529071830653113, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44330863791854813, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6671158251625326, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.9000015682158984, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9402383931222291, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7625236375939564, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.212581144485672, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6342567052209631, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.463373037622816, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8133169756566337, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5816431181268569, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.3201143748857564, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.526541217299581, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.17646573041871402, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 321
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42791636929363785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.092390819215583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08375089755679532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2572701340961961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.356481796124831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5645760365245742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.059834799711482714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.091460583498594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.913682659546535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7294479199165835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8680723967208613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21495213815883063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20649690288185307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00045104738979429015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6703536769055247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19398150076821907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4119859445581726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24088340847325268, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9231236986436744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20957728604194004, enabled: true}
history:
  - [0, 4.377174090425039, 0.04383909384659148, 0.43551706932274914, 0, 76, 3, 6, 20, 0]
  - [1, 4.377174090425039, 0.10110861195804886, 0.5058564232463274, 0, 100, 6, 6, 20, 0]
  - [2, 4.377174090425039, 0.19676775802541024, 0.6657837794860072, 0, 200, 8, 6, 20, 0]
  - [3, 10, 0.8042188258492263, 1.7362661528472263, 0, 321, 4, 6, 20, 0]
  - [4, 10, 1.236709719124522, 2.0343339296050678, 0, 400, 5, 6, 20, 0]
  - [5, 10, 2.3792673306075103, 2.8258400191547786, 0, 500, 7, 6, 20, 0]
  - [6, 10, 1.8639322488768473, 2.7102991431459884, 0, 600, 8, 6, 20, 0]
  - [7, 10, 2.3718363009093206, 3.1278988093984808, 0, 700, 5, 6, 20, 0]
  - [8, 10, 1.886316876774235, 2.77971747645546, 0, 800, 10, 6, 20, 0]
  - [9, 10, 2.4548584218019296, 3.075120316440378, 0, 900, 11, 6, 20, 0]
  - [10, 10, 2.831254016608619, 3.3410606995996295, 0, 1002, 12, 6, 20, 0]
  - [11, 10, 3.0147482987069276, 3.2193602246640762, 0, 1100, 11, 6, 20, 0]
  - [12, 10, 2.900023140289516, 3.3031626704235535, 0, 1200, 10, 6, 20, 0]
  - [13, 10, 3.904310247770811, 3.6187599731152145, 0, 1300, 11, 6, 20, 0]
  - [14, 10, 3.859649415083368, 3.618391379001298, 0, 1400, 11, 6, 20, 0]
  - [15, 10, 2.960429448319001, 3.2650315850696527, 0, 1500, 10, 6, 20, 0]
  - [16, 10, 3.2388924061604007, 3.528125088020774, 0, 1600, 10, 6, 20, 0]
  - [17, 10, 2.4684993035173353, 3.21601652708438, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 2.7183250086979536, 3.402371164431477, 0, 1800, 12, 6, 20, 0]
  - [19, 10, 3.322006360378116, 3.682955074245966, 0, 1900, 10, 6, 20, 0]
  - [20, 10, 3.353271528724869, 3.9400981209216055, 0, 2000, 12, 6, 20, 0]
  - [21, 10, 3.577096395216789, 3.622190176647594, 0, 2100, 10, 6, 20, 0]
  - [22, 10, 3.363884632521551, 3.6234656805213517, 0, 2200, 9, 6, 20.01, 0.01]
  - [23, 10, 3.0927714150611614, 3.6489823798199055, 0, 2300, 10, 6, 20, 0]
  - [24, 10, 3.853599683589252, 3.9038000334215175, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 3.361502160342155, 3.909357940076616, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 3.341101618354352, 3.720143358183084, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 2.6522758900685703, 3.5393708309622762, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.7329868399939024, 3.313432441390595, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.4992465334042175, 3.2606218031194354, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 2.734335985029645, 3.2116066929302716, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 2.3546597796619415, 2.883546934545711, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 2.2434556640528664, 3.033338333230788, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.615047206837589, 3.2435221629268263, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 2.66438752345158, 2.784515557666984, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 2.354585390992063, 2.7331799738513936, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 2.611789710428992, 2.997003091733044, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 3.1756530208271965, 3.2210999323835705, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 2.532736116327555, 2.9466640108747044, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 2.4777491865710983, 3.147954138051382, 0, 3900, 9, 6, 20.01, 0.01]
  - [40, 10, 2.866858445226695, 3.610054113683999, 0, 4000, 9, 6, 20.05, 0.05]
  - [41, 10, 3.3349804443898865, 3.6270321884762633, 0, 4100, 11, 6, 20.15, 0.15]
  - [42, 10, 2.8206788242763094, 3.2752040158046904, 0, 4200, 10, 6, 20.1, 0.09]
  - [43, 10, 2.956802865988099, 3.3970474541290634, 0, 4309, 10, 6, 20.07, 0.07]
  - [44, 10, 3.0154745070152673, 3.4315104431399006, 0, 4400, 11, 6, 20.18, 0.14]
  - [45, 10, 2.9715824606463013, 3.283284293456003, 0, 4500, 9, 6, 20.09, 0.07]
  - [46, 10, 3.00845121514738, 3.5077956509370742, 0, 4600, 11, 6, 20.1, 0.1]
  - [47, 10, 2.959168172965968, 3.247287384698693, 0, 4700, 13, 6, 20.13, 0.11]
  - [48, 10, 3.5302622033604085, 3.4870420395014783, 0, 4800, 12, 6, 20.1, 0.08]
  - [49, 10, 3.3627884965674584, 3.499050049061934, 0, 4900, 13, 6, 20.14, 0.13]
  - [50, 10, 3.5978732081788354, 3.674138924512596, 0, 5000, 9, 6, 20.08, 0.08]
  - [51, 10, 3.166023590272035, 3.5616422458769716, 0, 5100, 10, 6, 20.11, 0.1]
  - [52, 10, 2.8872118303889773, 3.4497469237225773, 0, 5200, 10, 6, 20.13, 0.09]
  - [53, 10, 3.598256375429004, 3.7417641709379272, 0, 5300, 11, 6, 20.1, 0.08]
  - [54, 10, 3.2209865154253627, 3.62410896340169, 0, 5400, 11, 6, 20.08, 0.07]
  - [55, 10, 3.142175452565782, 3.4815728690294, 0, 5500, 9, 6, 20.09, 0.06]
  - [56, 10, 3.1483011240054837, 3.6537037414007, 0, 5600, 8, 6, 20.16, 0.11]
  - [57, 10, 3.54443948462389, 3.6161693099006227, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 3.8039526437817788, 3.680685409664123, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 3.619416380850374, 3.4308319912642298, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 2.9293262916710336, 3.538767332048298, 0, 6000, 7, 6, 20.01, 0.01]
  - [61, 10, 2.990932927150226, 3.381814881925234, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 2.656732667862294, 3.19306515310932, 0, 6200, 10, 6, 20, 0]
  - [63, 10, 2.421233584289174, 3.0832803128500657, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 2.7435078097267973, 3.389273776170682, 0, 6400, 11, 6, 20, 0]
  - [65, 10, 3.437643851251494, 3.5216349515601255, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 3.776917346790502, 3.7218411217252503, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 2.509106692827927, 3.2543018363309058, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 2.353355449720927, 2.6576400639510704, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 2.358496180035275, 2.8204183021868667, 0, 6900, 12, 6, 20, 0]
  - [70, 10, 2.5309624512723783, 3.0104677003808136, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 2.874806967802373, 3.2607536826539874, 0, 7107, 11, 6, 20, 0]
  - [72, 10, 2.5480485141275024, 2.8402450663510606, 0, 7200, 14, 6, 20, 0]
  - [73, 10, 2.884780580511343, 3.0963098652034216, 0, 7300, 12, 6, 20, 0]
  - [74, 10, 2.9359812618584904, 3.1738295637129768, 0, 7400, 12, 6, 20, 0]
  - [75, 10, 3.464258193998815, 3.524010168233722, 0, 7508, 10, 6, 20, 0]
  - [76, 10, 3.020012659568648, 3.451319709277264, 0, 7600, 14, 6, 20, 0]
  - [77, 10, 3.326427447865744, 3.5318750700950727, 0, 7700, 15, 6, 20, 0]
  - [78, 10, 3.0592033051767293, 3.488707529617009, 0, 7818, 17, 6, 20, 0]
  - [79, 10, 3.581651244807178, 3.2468727297436915, 0, 7908, 13, 6, 20, 0]
  - [80, 10, 3.1740984807109682, 3.5125628122872277, 0, 8013, 12, 6, 20.01, 0.01]
  - [81, 10, 2.6606414058293355, 3.2434204091019927, 0, 8100, 13, 6, 20.01, 0.01]
  - [82, 10, 3.0657057750883085, 3.2777277122567425, 0, 8200, 13, 6, 19.98, 0.01]
  - [83, 10, 2.7793486244799808, 3.294252743456368, 0, 8300, 14, 6, 19.78, 0.01]
  - [84, 10, 3.8065467540752564, 3.8346643787909933, 0, 8403, 15, 6, 19.9, 0]
  - [85, 10, 3.3786434468048894, 3.751452289997003, 0, 8500, 13, 6, 19.99, 0]
  - [86, 10, 4.12379230460466, 3.6399074896243224, 0, 8600, 13, 6, 19.94, 0]
  - [87, 10, 3.0097339642643313, 3.564750722618574, 0, 8700, 12, 6, 20, 0]
  - [88, 10, 3.8850699942588434, 3.7354676030622564, 0, 8800, 12, 6, 20, 0]
  - [89, 10, 3.990733834654081, 4.108143389735855, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 4.028888239054836, 4.012473893062928, 0, 9000, 11, 6, 20, 0]
  - [91, 10, 3.6245195279650675, 3.906742116341252, 0, 9100, 12, 6, 20, 0]
  - [92, 10, 4.192631013251466, 3.888932065076189, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 3.905863895065575, 4.018734330433751, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 4.311035348305472, 4.032207613693943, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 3.8280558976003567, 4.125880988406489, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 3.5975096481643205, 3.9265582840632396, 0, 9600, 13, 6, 20, 0]
  - [97, 10, 3.580335309889567, 3.721376054519487, 0, 9700, 12, 6, 20, 0]
  - [98, 10, 3.4066429632653903, 3.735817779800503, 0, 9800, 11, 6, 20, 0]
# checksum fnv1a64 756d2b962667f6c6
