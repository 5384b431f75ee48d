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

rng: 10591948010189558306 16876802187421115690 2102217448410801671 12725018872259501177 8140800917017024135 2838035169622345900 8740358357821682362 15385907258469748715 11462757631468722805 3056199141340619474 6691167504915505560 9084280954396034483 14651937857355818351 15710105526436198737 9222024579360321454 2768534320977554259 1683665065881766981 4353323428345521296 13945173073185756615 16784160524095995405 16113449181979426671 463233108424088141 15244030715544791150 18151837581765643205 6664195989731942226 5400484982416613563 17970771930003473906 5893357306832085640 12778202618658025985 8672274528658326617 5543572906869743244 15838353499480231850 9056787627124895835 4050179905305745675 351026705173713652 14161436078806769154 2925393964813230374 3095553448147133301 7195588909870056284 16542492570876122034 7300125440411718647 5922362502208884625 9065494222841306750 8606291666595634393 5890754943318986157 14327333671049879320 6411726884051591236 6544127856956774368 15857572453423792152 8224130085825998757 9702152994138860412 8349399637089428968 16264663277713048085 14004102671280468680 7213853344781699919 5058644460404482851 18357987696584262427 101062350750322283 2066240259393295768 4809659502354538092 1038329542800222979 9016286049716153533 4082266235876637086 9522301441800594213 1085907546687047366 136543557905823782 8341632531294492637 2801169007277393266 818486340963450509 17926101003696125632 11400043745943860313 8134160266483839372 2175200428014164625 1425905578999464333 8954196098458390192 14910788071475544807 3950141510832576958 6054694389516253266 15418400461316330851 6449533671887440579 4027358511383704423 2756921226910660553 5446007945788313100 14898517031209257620 12196585953368884733 14159990611133180580 8093490544577410190 15886409940330374736 3597875036449580214 3994809933330598096 2750776491827064205 7983132298161602785 14573757546015854043 10530107497759584905 460352785929978539 10495457979260231563 8747445413788434640 9762645008695147622 10116295076836310799 6044661768008073137 7049551037777861796 9952584273786383724 10861249876107891773 2506585982817564644 2113522592039238134 16021119234488093092 12063056375679506621 12287465411870573978 18366537722931535928 14599687415500137183 15546223376638213090 9816801184024059941 13861965817159689271 16299961785637377732 15930283312853370593 878224462219813598 12510819698278413590 6393098578629837437 15769614577308810878 12712920137463754413 5137328234515430177 4316475793600581902 1451538913101805746 5239030027235007099 572939465429360691 4226018540140033136 13320108733633988186 2639822916917350154 10031480039771631175 11346807204940809001 1018175222094679932 17672505427108416168 2303900156612706720 8569242966169646816 14784459658604761888 2798976410475313878 2053615363341426743 2535278487738025159 4118194355433712162 6471191143304252390 4947519170872862784 4470240387659204885 5828350685307592156 14570206957439172521 14981829767712442518 16757991648234763569 15316046695255864044 2395442037058436394 15721906630736921582 15549780121431068157 15951470778813441637 1568947984745475232 352416416012200294 17776376826624961571 14125682595568118857 17481985752606068029 14961530499329813120 16604441133691996995 7081654160102941634 17725907422127085752 12498823071715181874 967608878062320549 1214730067813201691 3124177359804936256 196248411158298671 2034625804501358071 5805368831398967212 13211237320696023696 15815566343788960343 935333196930684884 1549194825793952144 3354254820450377271 9292038120300542696 15376767448008283308 10818584843649795909 13921056841423629008 6814877901096140123 9218708676277719331 3818324587879538488 17408888148350448622 10209811387917694271 9000089466345887495 6674759876626869112 16890905288048395642 9462454963654264270 15966805226406497570 15549011514490629174 11617238087949802829 4866571212750009355 12835522771846976154 16345354110607535663 5510020807840878037 3589216814297162643 1760598322124059384 4253869945048362987 6750681774735910522 8600456596447158100 16551168256376047694 1348146110549732611 13940910459985591745 10061985515716278557 123933842462836530 8438901834412439549 8280292978911239690 7171670639339668831 3486118930752300978 12300153478882708343 7123105112653113889 11490096784582525255 3773527959663333926 10478116436131769985 2630367304533967803 14150086508012238843 3418727840225097223 13186646856060981472 10773726841708568096 3662854721578609534 15321043338775075883 832876818093058813 18304086506699816307 5539021240331809858 16457454790753735363 2190899917118112051 16215728803432650841 16543635089303248281 6614721042247654812 15524941841168781084 12202394432131762848 5697761958425127741 3755882296986849773 10154782546369093104 10129851338795484985 8161114019175165799 9881156205024273832 13546325966334616275 12156104122652633779 8641855917986368197 10800979105250932914 17094895631173192658 3293097456219832082 14680357135651237259 14673011880169082138 5839486358963331270 3596124954625070269 6501062475950752155 6431456118972988988 1036352465512665469 6119344398613229563 4700770815441564497 4366650414898018038 7398203307680475432 11027922973830505415 103034009350922374 18182614693023762582 7521523350833454370 15902329643303262313 6426606476416940626 7007842998921766130 13308174081681864651 7885718856483911879 8270108364405596909 7600550748039016846 4083601284203558093 1039120602127720653 8710496741270228922 5822753731311653767 9668810326400020083 18324055281042629893 16921747152249355925 5290688545557467985 5676183171989637050 17677825576990627883 3572186453710760192 9553794817485650965 1534891389978694299 13397322246551963727 13031565153547489266 17758957173897521091 17513282690763221749 11725122289856777287 10838500140921547205 12157999413388320772 17256634699705597198 2789889742122803273 13634952173743522342 4816451788782447839 2448338243472960659 12271938775194352313 7425022697301232017 5377393749952078313 11113049072528206498 12574146875174554904 15327765508336897029 7521521524189477013 12929776769670647627 2706370054726799233 12693276622788639435 7765946457255109848 13976490381273659899 480867482920917457 15627676615314516014 14456687405904059937 7849046123098876894 16747372159592154584 5910555984971496559 2719631333095116589 12132226742692726571 13213377228417143113 11118452727681915976 663761899257259391 13577206953168942113 17581319179114824748 281
next_genome_id: 10100
next_species_id: 30
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 11, 18], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 9, 14], [7, 5, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 7], [1, 5, 12], [1, 6, 11], [2, 6, 10], [4, 5, 9], [4, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1804290832615234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28179955520670275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8260315105009608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3333282653946891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4160235575587412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3545559783238293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15304486454887578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17448245072910723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8658231496360375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3333282653946891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.771755492338214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7578100346034846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6330129689804075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9763206839841969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.566431799222171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9841079785544211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24300071036594417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3925242108427619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05341760531390771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8185256746889384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0550661197270648, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43230637293117236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4160235575587412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8352621401609075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3925242108427619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4832280404888927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9275033712390202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7518940762560626, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1804290832615234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28179955520670275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9025674363267098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026891350559171218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.103059231308507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3929319448062074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3079029679838505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24560001274770604, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.769531127604818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28468779528383914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9531095588482383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.887281468785771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.506629775417257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7156948782677259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37991328424117665, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1995090266841806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24300071036594417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.82156529005004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11010652625565737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.174659746344836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6126668860032808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6312290795827031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6879834009768543, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1804290832615234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3921135279544822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8315351695468334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396183572821318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6312290795827031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1804290832615234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9333927966410052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8658231496360375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9075258609101453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1786036614705925, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35878875369942376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.58802860587718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.334845239494475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6026173451166703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14170266227773232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5639861201013554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5666516427130859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3925242108427619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3754053013749713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.644078267959348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.536439010982378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094535521510361, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11388614238689954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.58802860587718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27187688288914846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.924208738303242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30886539341105845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387886391325374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2118607093628266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1117796755527993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.211747429699408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.063700657567331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6026173451166703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0987079225353287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12727722478651118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29743269141603634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061187850820504285, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09183412222524434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6050641516715777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3925242108427619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.00978680599493574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23489787229069736, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1934175276813156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8946223604784356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.82156529005004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4956082152932373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0812334909268027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37991328424117665, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6947328285814494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2899237372917707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22631968423409426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.548711365549891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34725770647007903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18330372499637226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33735602331602066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6312290795827031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1887038158833647, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7747579321915897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4257108473672027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.043331597340941795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2386698064525214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1259694057758185, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7221736073404434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1995090266841806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580017860498245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.043331597340941795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8315351695468334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48662999934927853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4160235575587412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45763002336437036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.599230832342999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6648401622661337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0740710075255457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3767029495239864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3174513259708585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6026173451166703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18472305250900137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2752435831746518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061187850820504285, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5088692224035957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6050641516715777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6268628166029844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9721839324984948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0038326065873787174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07530923837523709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38510600462674793, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5666516427130859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15958571068645888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19764030014771852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3929319448062074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31335322962195367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5865553265877732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5074616700067128, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10884111398077466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.062130953105138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6670468450584661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24486838033515013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.046616605551976026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3929319448062074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8894139786331536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7756251721246525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094535521510361, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.451539944109526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.183602496829925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2852306820406645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5425141755265102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5937583940278195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.599230832342999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37525078293788566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4314760761087724, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5541245569807758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5934207131866279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3525287434456089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8973754361847757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07530923837523709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10884111398077466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.110479089974477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24486838033515013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.01441702635197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.87246161049578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41907859063498853, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3333282653946891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24300071036594417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.82156529005004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4956082152932373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8185256746889384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2587541440198238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10884111398077466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1995090266841806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.753534841524024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2354553991048736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.548711365549891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6614971063314641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5984919801143902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3552697689981695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094535521510361, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5955943891675612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5425141755265102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.599230832342999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7781203494398441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6495913881626976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061187850820504285, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16496603426838036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36028580581787906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7207123047019619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1834662969071779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43230637293117236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8352621401609075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0987079225353287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.343961159339662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8659892489125319, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5940068603004526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721679966522147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11145619934022677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6026173451166703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.050031002150175946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9109255129630698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061187850820504285, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5832696101226745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2091458647158184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39262981521253104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1703137965424646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24486838033515013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.331930655220611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4956082152932373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3112679371669596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3094535521510361, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35022194088059316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5666516427130859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24486838033515013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15304486454887578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8658231496360375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7756251721246525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2709832806203991, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43230637293117236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.008132257436173074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.084381914652568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0134395467144315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6183248781137107, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3345539992572395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22822009603780358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1321877839052984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27339436400939876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0346789113432935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37991328424117665, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06337749305555725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1047539109850608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.599230832342999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8260315105009608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.412901437769522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5425141755265102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9161566238035133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.599230832342999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9897144749992322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.514543269149307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24300071036594417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7318184766776762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4497545957151625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3333282653946891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0977477948665366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4160235575587412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5252681814588822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15304486454887578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8658231496360375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46502874871117417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3333282653946891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5780230428999213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6199855518894971, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.190638039348801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15304486454887578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8260315105009608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.736871609625164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14699437283091832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03143994891356039, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5541245569807758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6050641516715777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17287596160196605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6268628166029844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11666100197817997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04426874128264835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07530923837523709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38510600462674793, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10884111398077466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6050641516715777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6540123423582016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5974316456700389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2493301335578388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4014292471310683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07530923837523709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38510600462674793, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.006595567817258258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.392037289146713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17448245072910723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8894139786331536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3333282653946891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.426130621056297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4160235575587412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0363591456038446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.82156529005004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2635716042401761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.501566713080992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8185256746889384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37890636346734663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.018674660384686848, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1934175276813156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24300071036594417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6649507310427478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.021900894294280715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4956082152932373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8952683683467358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25449360051619757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37991328424117665, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4207339530594505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.198157571676151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8135516880456578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5425141755265102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.548711365549891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.043331597340941795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17448245072910723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9767916203740734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43230637293117236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.267538092923836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05974567560718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1794519797751333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3491749612973174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0023421493035134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34593454535537116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1842063219528336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07135413150245229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6786558449250917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2137284381037337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5995592847869338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24486838033515013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05684238332991309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044354290848201305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8894139786331536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2077276831159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469493173611748, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4560518953937533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.821172090742772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15461657945463592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.574628869953873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0978773697153676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3008057934923518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9354273284541162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009595549469942254, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.010046647290081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3707345327303218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7770515152189814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9362795913335527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4819318305055341, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37950616340443744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6472818884300913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8491603395772218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4350216129155875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.613501779719549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.347507211930033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5114289594165896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724765182672153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9123565345625858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6388500870714318, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2356295732210687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03761046363689369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15255973407686252, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8512720076654006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.184484284856815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9817384072272455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2479561462190567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2053737776797122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936504440659712, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2782634278503653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3929131668597918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6704159969594637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15461657945463592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19362276659951203, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1987074483001052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4087358784534043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15508648961016527, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9577927615016901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9660461472807875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48065999493509837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9123565345625858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.647604333351829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9414023645744545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9123565345625858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2032504498307066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7538308384565068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.821172090742772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2053737776797122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3617114765371725, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1103661549165063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.991646486650681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47701410029389335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1314503191952695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4325133701585634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936504440659712, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7247619538651724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2581536118015415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15720064637188697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009595549469942254, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.419392362869923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5228805265190786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1014844578228438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9442564175401542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364151125265996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4240570479248782, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.647604333351829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.2670842082844835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.779809544310975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1014844578228438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9913227204822227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6251565824215061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.042817069368059874, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9363943942513375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.035278851966197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2656368151354571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1037918042348844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009595549469942254, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2270418380586647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4560518953937533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30783571429728074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4193422516987052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15461657945463592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936504440659712, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.11601346569948, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2940906332216595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3397675935370611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4494033598495293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9980836478199118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.117487963075893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4249395270129064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5138955415098769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2762250910159003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9075500345187504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7522344223565887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06404013633893446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15461657945463592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29262434083762506, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8491603395772218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3707345327303218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0430438917929439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5114289594165896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23966544347672847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9123565345625858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6993375767122647, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.647604333351829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.356303553113378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1014844578228438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4496833693213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4546856485028979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3081397782807138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.042817069368059874, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.276813249331932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21691805259059244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08789464071659014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9980836478199118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.199051325418655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07829675746884912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466983472748968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8392011783301843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5138955415098769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.637767375497837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.542215546782046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0903846745831713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0261513700624205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.373784752549784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7125908052720338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3397675935370611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6818754786492026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303361312218034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.822703814732711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9286345075927317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.534022357956391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3125438696089362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7639398614108226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009595549469942254, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8827874670356537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9971777227904028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.667687919891045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4087358784534043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107725364852803, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.953298893888726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.821172090742772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15461657945463592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.647604333351829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9219129947673976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1014844578228438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5849214025299512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17288342139195811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.042817069368059874, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0794658594600213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48565167440130885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25468497548091995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9018168511421177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47511577624089674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0322186537528029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.132403557941105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4087358784534043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3332729451047273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6501766007888365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.840382839054093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.30219156848305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4404446215155402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1982116692077974, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8491603395772218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1672385848761486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3707345327303218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7648474546073467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5114289594165896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7724765182672153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9123565345625858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7021430489837117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9980836478199118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4539378637534435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06523766927661301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4863577211163337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5623403922422883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4189514273855393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.913426833866033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7113445871631798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6389986206464632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18480625497501213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2957896892151042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5138955415098769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3488964231797518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9442848682845695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4087358784534043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.790879627047507, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5398802755654357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.939086100750168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.315613477967898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6450289415344057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5623403922422883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6696270670471036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.739344570953713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7368827123333965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8645170679741478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2053737776797122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.507022816085589, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0605752996817452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.985772209018064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4121805705803903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1014844578228438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8167283070038838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2443938584820769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44964163084072567, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.647604333351829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.410650929499812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3132368414866558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364151125265996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549568550778075, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.348458802378006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20294365189657193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3397675935370611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5948926609454692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.190017975248068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.618185432153112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5488165801561835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59554036463446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2763499971495625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5936504440659712, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9155060047203054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9980836478199118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.780077051857724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4249395270129064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6003177526756747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4644690004610349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5138955415098769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011217589572804165, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0193679400233817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5738899103921877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5381264937130874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6462832283608231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5773791806076933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009595549469942254, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.098048604644642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8898605810080875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9082000252111866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2518813248287644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5204934553836895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.636911510123854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4087358784534043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015775351714558076, enabled: true}
species:
  - id: 23
    best_fitness: 10
    last_improved: 41
    created: 41
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10057, 10069, 10071]
    representative:
      id: 9938
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.03856576026529612, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5784945024548557, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4415478590576094, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.893096403742345, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4869254298384298, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2140121931009981, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.140968806307728, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7936913641084885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.12380988866880316, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.38510600462674793, enabled: true}
  - id: 29
    best_fitness: 9.634112597650299
    last_improved: 99
    created: 96
    members: [10050, 10051, 10052, 10053, 10054, 10055, 10056, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10070, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9982
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.801664603686269, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.715783078738761, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.9823297747626105, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9205661419080633, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5103463915365269, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5736520348951003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.627356182937038, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3463464396504381, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.196470155181271, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11273167480431115, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 412
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18028364704825606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18369658035484693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30239514452448635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1707599758684885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06420546193583898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8127029405073376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.728832675387949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.034080745999908624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
history:
  - [0, 7.222919675142424, 0.10349685086945723, 0.739916565368983, 0, 92, 1, 6, 10, 0]
  - [1, 7.222919675142424, 0.2479400386651788, 0.9964804378320492, 0, 100, 1, 6, 10, 0]
  - [2, 8.021286940143874, 0.5059697930599532, 1.4521839704729111, 0, 281, 1, 6, 10, 0]
  - [3, 8.021286940143874, 0.9571593956348184, 1.877956059207251, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.6483611522652517, 2.2981888875299346, 0, 412, 1, 6, 10, 0]
  - [5, 10, 1.9247266081138803, 2.635427263203829, 0, 500, 2, 6, 10, 0]
  - [6, 10, 1.7442835064894815, 2.3865286285776537, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.1740579594470297, 2.6612016026210727, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.5188004051278328, 2.921987781933243, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.6854272390817686, 2.3911447922028355, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.5678543192998906, 3.056371835646412, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.3160906647223296, 2.8889911688479986, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.6021054775477723, 3.002707567488026, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 2.8019020735141744, 3.030248001798096, 0, 1300, 3, 6, 10, 0]
  - [14, 10, 3.0376087261859714, 3.2374261925720766, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.2565277161406057, 2.637118805048646, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.4502521842723364, 2.666960366891951, 0, 1600, 3, 6, 10, 0]
  - [17, 10, 2.286357987288251, 2.5504797590249932, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 2.3208934656061984, 2.5988333339750906, 0, 1800, 3, 6, 10, 0]
  - [19, 10, 2.6306655760241022, 2.7614967965031583, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.9944200378649737, 3.0898520810150325, 0, 2000, 2, 6, 10.01, 0.01]
  - [21, 10, 3.299709752707433, 3.170831163720675, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.869808110557177, 2.914527481641468, 0, 2200, 3, 6, 10, 0]
  - [23, 10, 2.209746465534794, 2.486871707772547, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.6564989854491325, 2.7767713084823216, 0, 2400, 5, 6, 10, 0]
  - [25, 10, 3.164030599367693, 3.3457431163108637, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.58916451137871, 2.916997372211829, 0, 2600, 3, 6, 10, 0]
  - [27, 10, 2.858873375261378, 3.0824488887771855, 0, 2700, 3, 6, 10, 0]
  - [28, 10, 2.554332703504669, 2.959107452625539, 0, 2800, 4, 6, 10.01, 0.01]
  - [29, 10, 2.233740303648341, 2.902109740073294, 0, 2900, 4, 6, 9.98, 0.01]
  - [30, 10, 2.2863338063598366, 3.00109391420715, 0, 3000, 3, 6, 10, 0]
  - [31, 10, 2.997139186020157, 3.546835589507974, 0, 3100, 4, 6, 10, 0]
  - [32, 10, 2.2686402851651972, 2.858474381934261, 0, 3200, 4, 6, 10, 0]
  - [33, 10, 1.6394056552198284, 2.1438359725550806, 0, 3300, 5, 6, 10, 0]
  - [34, 10, 2.5511632135294446, 2.4676646215498743, 0, 3400, 4, 6, 10, 0]
  - [35, 10, 2.5935718908331302, 2.881253716265292, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.6156119390419814, 2.877975538817121, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.3659715460894652, 2.580965164313505, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 2.2924776457953318, 2.5763514430629244, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.269186684131086, 2.58343718041071, 0, 3900, 3, 6, 10, 0]
  - [40, 10, 2.226369503735134, 2.0668684268472175, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 2.272668252895916, 2.3196873071695663, 0, 4100, 3, 6, 10.01, 0.01]
  - [42, 10, 2.5030358088832947, 3.1487328927475366, 0, 4224, 2, 6, 10, 0]
  - [43, 10, 3.2389376194085666, 3.725772347277883, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 3.072312926552871, 3.558590415983079, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 3.4401539914651624, 3.844009708264796, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.821560632133274, 3.5291467802255743, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 2.532968332576177, 3.2069185292026083, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 3.021345293018848, 3.6614335322444753, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 3.473641144211957, 3.7721639555075472, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.1422283870537884, 3.206740578365718, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.5669721734887077, 3.1553041958076538, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.748892928731247, 3.2256483119330976, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 2.4962839785639694, 3.309740200840715, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.4860237472415205, 3.2726619128780072, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.5015498596114742, 3.1075108737450527, 0, 5500, 1, 6, 10.01, 0.01]
  - [56, 10, 2.358004336795796, 3.0699759365088752, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.586570537665868, 3.22734760151391, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 3.0211141385400775, 3.3480494157941205, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 3.4576983238527195, 3.696152928909649, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 3.0577743450892982, 3.411606366920451, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 3.0438523066412997, 3.80292773996763, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 4.361842479233455, 3.8225089881315797, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 3.621693489234662, 4.075497203053563, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 3.430230905943702, 3.915265471352837, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 3.1280923958214744, 3.67345206112769, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 3.1060281641013683, 3.774497824167821, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 3.0060419684672595, 3.2531354709312166, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 3.003044532773653, 3.4414471390972645, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 3.332061004825802, 3.661009281199734, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 3.1716724484406775, 3.6485447036636356, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 3.4489768905256057, 3.587047477168785, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 2.4435609398163294, 2.93485052510865, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 2.4376503148894946, 3.289527034108871, 0, 7300, 1, 6, 10.01, 0.01]
  - [74, 10, 2.5447783514647306, 3.566771066121843, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 3.1692761773329248, 3.5477414457336627, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 3.069693977712621, 3.362553720386212, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 2.5760276225401206, 3.1495542996587838, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 3.142129714682621, 3.667873240554072, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 2.8029382864074592, 3.350902115888934, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 10, 2.683778976526745, 3.1203000204761997, 0, 8000, 1, 6, 10.01, 0.01]
  - [81, 10, 2.9483825389574663, 3.4510258562795295, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 2.942957838604475, 3.507503317066374, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 2.5614691436438766, 2.8641089202614425, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.9818063452647683, 2.5857116576109425, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 2.5089832004699164, 2.8789305616981613, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 2.562630617460956, 2.831176706037383, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 2.468647750704305, 2.9321667626121553, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 2.986415687028217, 3.158658593664736, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 2.0836387682205553, 2.589587406007623, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 2.049281792513696, 2.4810542609478037, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.574344143005183, 2.9949590131533257, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 2.6282120060966823, 2.7536174514199883, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 2.987935251307541, 2.9949448863333115, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 3.2711483616169614, 3.204542388002942, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 3.0727451076389993, 3.0345973942474833, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 2.6110778930654845, 2.7730607896083015, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 2.1122057270854584, 2.503658501018508, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 2.313377517904673, 2.789625382270534, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 2.534063582077391, 2.943468848424314, 0, 9900, 2, 6, 10, 0]
# checksum fnv1a64 3a68c332d4c814d9
