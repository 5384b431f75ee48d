taugait_checkpoint: 1
generation: 100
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
  target_species: 5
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

rng: 5763382535183976924 6260556566603815278 793904558265218419 2037091672166411694 4325472769000523948 5226082908292485831 11471427001087464999 1851895242282159792 2638974582846511152 17998327996135827944 10820914911096722180 10194874141019851143 13248131363412103252 1954406538872285538 12503100914573258925 5506314062671170424 9154596721756213906 13072874451400660596 5666344406117047744 18167408527661635314 4540336338126939785 17805096802553780702 11470954622888505214 10557272811772485657 2118902374285073229 17361611332872182360 2705297118070981077 6982246563864854303 8925446439030686325 7199067703726750731 11163156289165596994 6991070681957568875 14432400791671709829 12563304119580894029 8657988366972291941 7968199099000215693 15061223665764796262 5391082664720453735 4406478367460479285 12761788091286902365 988491665400902692 2326779646213473725 622863760543650539 15557085374243815653 17999704582452081058 1559931788089649378 8199197855938858842 3605720643672362037 4639296305799327332 14744697627362248751 2872616865853201139 17549266950092711788 4733335138260585564 11033129231596256801 17026491716630579224 3958593151431417602 13295399775840275665 15014307072901247395 14872463424811429994 9369803105677104623 16386498311377417850 10602733757842921736 18142927130392122073 15232024417378779140 10925631868015106699 8108913748125995784 196860303670707485 18439284459273828613 18017082100401795075 553401851990157231 10861862244532583923 578299183521465097 16622902364424825897 2814022901846305645 3775023895182880888 4125259992974292398 9890328685247472760 12692751630472490139 10146567594911106432 15311850197811026593 4113143480810918244 13845741829818265926 4748431463937776396 17267359507688805266 1953731078874092054 2788267655771842835 8661316426793802114 6436403516907938482 4679310443623886955 11929838882281078457 7921024225289577215 12582313922943598729 9473906618933201876 4189805318001691411 12488606255908819567 8574710130327663471 9954118700085899156 10996980517589017448 9748303905920131107 14248440509286759369 15633619710234491483 14978596786580493144 5303272618299272309 10307444675000780250 16841144202737840221 7682235613138362845 8332363957782560779 7222090471103570822 10623087603636759213 11031114590991745987 5825105161010471958 7287049204645823901 12351271832427348666 12324212220562368753 16008451584248477671 2948547436527371571 2245651653797042274 10505291634711183324 17730926909932508823 10190359044737613989 4230621593743101763 5134179049074282334 5915631180146008422 8384417017733072692 17990106421647154481 12354520163919466363 10089367765913051972 8995456509035744785 3076507990496511399 16557538501818554265 15567383755848865900 16174211228437774415 13420400290632091671 3084673001094146088 8674240130452697595 4575654033388049862 16372167142869824680 12456830335039323798 17413508764379492563 15249664570657474707 17117693021887010871 3289850542714783368 13324106359775481633 6824129114974121062 12755000899988887404 16526507500974745697 7101818826016459788 16445935515727224758 3425756902382155806 5385649049077862227 18075337720426145067 12401135149724147056 4602713384321992462 11569429389146129107 11857037804424474832 11931547791100922420 3443026547028343905 3847286345115575327 9277207030680199240 12681976522159809178 16220508709543256644 17230672319489533058 5876267517333544404 10337671729867324435 17982655412922468357 2397621846455260815 15004919429801165783 7464670034434668155 17759366328890401830 16969524905341304304 13717833414211441166 5875532022058185472 2673937459299550845 3452635103897459580 17274192887999659924 12768495350474332359 10148154031449917903 4838640756408042032 9029448885116186184 11775295923696932711 4093266977393502568 9736339748959758727 6716249826841365549 17612167575037378042 14367591723435241996 4250759045310411732 16840303075962635873 17760787018407750874 15634742066040086342 4913543237425931029 4927996658920717042 13325141867587430525 6691801347589736302 16068759587464123932 17241036580844180381 6447870284621817836 8872780862159835912 15745226609670834168 3990070007341791798 5157128650293157026 7547597148323954919 4588346318309127416 15725087328748811170 10267356823580412355 12356163236922891631 8579021532714873015 14032307959413146666 11797360109681054218 15116040074927924492 14763760763682566437 1615565154563878701 4075651913636739928 2458245592287315539 7507325633328185797 385769598719909850 13027487790532848099 830321781059658892 5964021151509289497 16426588954258115448 17415860216226029746 7178610018307608190 504163723482365801 16934521381193308077 5704931192269981874 6072642427377168785 1831807696916375288 65195019412311625 9821657152563046048 16327361278026410070 9608047170828060985 1835809474917497522 7705624653016234845 11987280470132017688 16530030009716253268 4500904063338562329 15818762249427308457 18357317391376798876 6515545033309296898 14631416543221689368 7580465268672267260 16627385622623222462 9512317818209276680 1206370839037182884 8261547509808267550 1829163010826931103 835481223906942761 9418449768961670519 4898500333145741998 6005576304869397571 3452499284264935991 7516978329667541671 14199807762082197599 6149123614868713535 14323343096514274297 239469553718267229 12402374920804198966 1629660276816786180 4021763290971929672 9869578569215103986 7731526027490920891 2075003832852481583 6510808753675187873 12213694788370152472 10816664612288018935 13063381161608887889 1251840711919756296 13814567593512776257 94628684703539524 17059970101149461878 6856698788811278631 12595676432183535522 4043930911789075654 17065099960552672233 16169858534700056554 1794882104356216320 13702337664627900556 13785781196270458554 13247382308759876226 9503245056027604096 2702160609451849377 2863521946759276635 8559441733098138990 18233917726850691490 17544023520222708976 11316201923122497451 948891755495596803 2791534737249782523 15094937482773741941 7617354472371325317 18393558561387812958 17080820883128676248 9546435937356073924 7045014706317506040 549046972090984787 14217359714511735110 4903045059269889658 6699185155520011559 1653290842321892243 1327430301571320493 13590365731905419386 13506540456333006517 4729534178808540283 6856479879018020492 13516642507432376758 9527265106290794826 9177025338374887741 2161031851046643290 280566652253008920 3746723754281785844 3645885605510161720 12411405276457979410 15716025186459365082 242
next_genome_id: 10100
next_species_id: 102
threshold: 8.4
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 8, 21], [10, 6, 23], [11, 8, 25], [12, 7, 27], [13, 5, 29], [14, 5, 31], [15, 6, 33]]
  splits: [[0, 6, 10], [0, 7, 12], [1, 5, 13], [1, 8, 9], [2, 6, 15], [3, 5, 14], [3, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9654271211175247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6962080854696457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358665075878714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9565909134346295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45251420686135635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469589118071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18384587308225586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7460345331372673, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3502046363531554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26324776524291527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.649218983543748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1754953451960286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6962080854696457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358665075878714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8540616355696685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9565909134346295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1484660189951994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4945507000739082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4034260533333463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.586065537289014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34545847432908405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9927599807294456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14892308689268213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3403694066002142, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10225495756589997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9160589223999454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8256892976635952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8625146303893114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6856776893414526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08663671568584674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8360916756682604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3650666196519079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7844393170518766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5758193794743093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7755887100187708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0644590405402186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3016123573976819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6999344094862415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2498299107216688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8999437216427026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0377081008209759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358665075878714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1484660189951994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7536761540470038, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5892136982464706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469589118071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7554256049583463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9927599807294456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1623585610666735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.462624142625714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5693733370286096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0244458915826644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0694559293666575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17351182576999769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9972963482742467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8200308812434263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8798935791033993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2138262988383752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9215611118397589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8948925599659671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.96427317315296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15843066623577617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2996247383345587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9902951668510012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34251577621892204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18746212044517718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0032563737022792694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26324776524291527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2498299107216688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8999437216427026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0377081008209759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5923984892466188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9565909134346295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1484660189951994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9240152316186561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4034260533333463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469589118071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654289266480638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6779682840482386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21661718168942729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3403694066002142, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9654271211175247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15733789873908832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6962080854696457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18818563569332192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4004231386609866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9565909134346295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9866432956080866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3650666196519079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7844393170518766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3174535037204429, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24434494022530961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0644590405402186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3016123573976819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.140131457543393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9213588214715916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.992383072147297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8363608906984157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358665075878714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2117323031100513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4256163234401173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45251420686135635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469589118071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18384587308225586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7460345331372673, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0535896436758887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2862802797270918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1253114058901703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6962080854696457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358665075878714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6856776893414526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7844393170518766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.96734960551689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3221685804440235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.427750374314421, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3502046363531554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1401522137904996, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7349457609500061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9654271211175247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.778747487494658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6962080854696457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7477106479521318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.486823069337564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4134138104438327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0521171553845576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45251420686135635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14290708833027088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5077488318112198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3502046363531554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7026230194418797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.207059316529597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3565899494787863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8256892976635952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7477106479521318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8625146303893114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4052536413954501, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3450598268295115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8360916756682604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3650666196519079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7844393170518766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5758193794743093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3033937711874644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3230906568190348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.462624142625714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9654271211175247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.992383072147297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.590766904026351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9972963482742467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4075184529057234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8798935791033993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9565909134346295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4256163234401173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.348046844265954, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5052537625001399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5201363595083813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9902951668510012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.062367614183343634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3502046363531554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8626623584586568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7279253754896908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8256892976635952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8275378087474023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.332096410761853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9977939996384584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1598802837719444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8360916756682604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14372923027984807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4003455598212033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5758193794743093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14515725753232328, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2470085504579125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03911611385409007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26324776524291527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2498299107216688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8999437216427026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.285792288046665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9565909134346295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3650666196519079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7844393170518766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469589118071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18384587308225586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644552484050671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3016123573976819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32964333171185906, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32293514308823096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5693733370286096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9402967347670259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27177417458789055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7477106479521318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2581652885527268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8840671394466515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8948925599659671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7812638087919102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14372923027984807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4398835913604944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9902951668510012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5077488318112198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.832879702939713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9654271211175247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8016238912892164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33438891786970537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.583043083909003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3374507621394558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6805727463884459, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3650666196519079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.211695443841112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4803433801681689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18384587308225586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0224633718545957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3502046363531554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4616500926076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5733806505902743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8344938856335213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.060349570415504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358665075878714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.14598755258046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1366545023200167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4398835913604944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469589118071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7460345331372673, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2648635974134046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8626623584586568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8256892976635952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7477106479521318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5776239417642561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25083489200368053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0659971645088557, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10843965551412194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14372923027984807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4398835913604944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5758193794743093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5256851742087443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.648783100559057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5884249357168878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9654271211175247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.992383072147297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5458985288562707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7477106479521318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9358665075878714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10057478052839497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3450598268295115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2240733192500635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4398835913604944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4003831631659512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3221685804440235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.427750374314421, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.648783100559057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7063384867418399, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.262911073059973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2862802797270918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.724178425742228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8256892976635952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.278975906431961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3450598268295115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8360916756682604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3650666196519079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4398835913604944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5758193794743093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.092827336140161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5077488318112198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.648783100559057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4515798439395455, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5500077241941446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9846978075463795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9648705412083081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6962080854696457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.831287580836906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9129834876854048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0702948221721857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6556429115542574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45251420686135635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469589118071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18384587308225586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9914687716869143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2939928152606677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6339506272410667, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8626623584586568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8177541991645227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8241898615452002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3674992435899416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1696833599112473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1368288802041046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5221579299195982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182279746754928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8923352663721649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4398835913604944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5758193794743093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18384587308225586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7460345331372673, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3502046363531554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0994577200845184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5870888270943709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9595328304738764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2399524008856533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7172344713523078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.120591301415561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20211618820479804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3116989401364374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5471414778943531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.212883210558843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37605888752760347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41283446319419653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10528103229168029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2305385644479946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16257568901168315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33990937768775537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2360139645667934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2890182490710886, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0994577200845184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9595328304738764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2399524008856533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42467009010527074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.120591301415561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20211618820479804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0511918566289182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5471414778943531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.212883210558843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37605888752760347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41283446319419653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10528103229168029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5289098455687764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09228086277822703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33990937768775537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2360139645667934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2890182490710886, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9373150653937576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06785791488565848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3090086697674734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8679787089341906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9520098839844411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9586293297498639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3019978425500154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7036006814550404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2149476652030211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7282888523951743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4060229597044689, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09510718363267678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5737693857938686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2102456269897402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8456974586400191, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.094303978740656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17380578598578603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3484909966461898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8739531899504602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254632646534864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9556014710978387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7036006814550404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9573575621263679, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2149476652030211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47247142996677605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14290729145543557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.029624483086462428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5737693857938686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3612373400652111, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.234679072994323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5723041337778028, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.905144864050225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06785791488565848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.361317934743929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.304882462400747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34173654043328816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3019978425500154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7036006814550404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5151303310592296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6664589259648739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.696998390716308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14290729145543557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6445444668607523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9037294092387436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5534320290302297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2132668014377213, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0994577200845184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9083502751613863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1681875739379982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49759966394542765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6164758040934721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.120591301415561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20211618820479804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7885299930411296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3104384613120488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.608725931985096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27930747521703614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41283446319419653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.645634628676499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.181352852713248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.691238963679018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5534320290302297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8638081309738468, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.215657507199039, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2776483021333833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8175033623441608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4763300851792488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.608233287953432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.304882462400747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4188949554286153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254632646534864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6459513819992413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5521108766691798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0802233780961625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5151303310592296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27930747521703614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.696998390716308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1514078557968792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.181352852713248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5737693857938686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5534320290302297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2890704770053611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.471949510409279, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23832006208621725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9373150653937576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.4441385779286735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06785791488565848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.087405088678961, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7989676733333628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5531360042229589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9556014710978387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8603790193295103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6900684894918974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7282888523951743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1514078557968792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.029624483086462428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5737693857938686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5291493855346163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48317463244952885, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282166803035679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7675601248028006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7927558355771976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6327702299132147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.746869843347911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9520098839844411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5911695181465748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9556014710978387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2775777013371976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1336272672199772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6900684894918974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7282888523951743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14290729145543557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09973975896456701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5801249658207266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2102456269897402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9084360873387434, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282166803035679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9373150653937576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.024113251587687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06785791488565848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.966946177605087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.182489353650361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254632646534864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9434803021594584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4688934626572259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7036006814550404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6900684894918974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4751223903068136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.358961177870639, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2449175524229667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5737693857938686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9280763805571399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2261811898712776, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0994577200845184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5870888270943709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9595328304738764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2399524008856533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7172344713523078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.120591301415561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20211618820479804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6369438921533488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5471414778943531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.212883210558843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12600858788670327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4148934088677631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10528103229168029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24728125044779836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16257568901168315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43175253691780313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7272810331817123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2890182490710886, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3965092321302942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9373150653937576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.233916524135921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06785791488565848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10899875407623094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5877264647464724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254632646534864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.36978906586033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10613054304367875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9513694048316017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4251747730837588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41283446319419653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1514078557968792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09510718363267678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9523689747151809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.618541509836676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0446295275193282, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2776483021333833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9083502751613863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08731164078110842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.361317934743929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6571271185656752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34173654043328816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0404002533047856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.094432956411236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0572410046452079, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5151303310592296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5090055308107503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5476017871258497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.645634628676499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.181352852713248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9926245496324191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44016582573622154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.19702122730693, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08346696423018904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0994577200845184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45063945419242546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5870888270943709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9595328304738764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8679787089341906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9520098839844411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9586293297498639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1496925800854172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5471414778943531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30312497867546123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7282888523951743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10528103229168029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09510718363267678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29765430203404475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33990937768775537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5723041337778028, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2776483021333833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9083502751613863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05404672755896056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.361317934743929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.304882462400747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03984527684229394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0404002533047856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.094432956411236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5151303310592296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6284005628842226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5159289274586957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2308051067228574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38954502799006296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9926245496324191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5534320290302297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.19702122730693, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0994577200845184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5870888270943709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1218558863920323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2399524008856533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7172344713523078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7332769052762517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20211618820479804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3116989401364374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7848418322664896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.212883210558843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1252761738155934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41283446319419653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10528103229168029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8628114572726066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16257568901168315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33990937768775537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2360139645667934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8287685687451382, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282166803035679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7310009230626173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7199835511285282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06785791488565848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.087405088678961, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8679787089341906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254632646534864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9556014710978387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9684634123093345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6900684894918974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47533414069707924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1514078557968792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.029624483086462428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5737693857938686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0152386643257951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2261811898712776, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7973431541611347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5870888270943709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1965217815461504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7601524647666247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7172344713523078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3389666217411906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.36978906586033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5471414778943531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24170682333490048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4251747730837588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1314740822216591, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2746917314595745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09510718363267678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3971982585907993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5131830600796463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6185806046831173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0446295275193282, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282166803035679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9373150653937576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.4441385779286735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5870888270943709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8764071498386328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8679787089341906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09533725653032366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6156415888884186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6514533499864141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7036006814550404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.236322433941799, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4251747730837588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7282888523951743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2756373170115023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.029624483086462428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7283006689960708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9476962532766378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.732689244605969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0446295275193282, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9373150653937576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.796379966021243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06785791488565848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3090086697674734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8679787089341906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9586293297498639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9556014710978387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7036006814550404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0208084697625774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11874219139496611, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7282888523951743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4090835591425613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.029624483086462428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8221083374973523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9476962532766378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3115704814553049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5686896307884264, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7502463213631603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3159212719872886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20362626506981074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9595328304738764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2399524008856533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34173654043328816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20211618820479804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3116989401364374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5151303310592296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27930747521703614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41283446319419653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.645634628676499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.181352852713248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6164240050700529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5534320290302297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.242119113731876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.19702122730693, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6292355538025152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9373150653937576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5870888270943709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3362761010239506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8679787089341906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7172344713523078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9254632646534864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9556014710978387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8623144623608365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7036006814550404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24170682333490048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4251747730837588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17171744405836642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1514078557968792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4865308849354833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29371358442320755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9476962532766378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7893767219080954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0446295275193282, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.204266940108533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.594735020174714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4263894290111794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2373171957816904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.684815090833774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11614716181201667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.292074544720498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4311404665423635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932411771861772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8646530548202893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.712489371842578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1387142791345684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.676538524527559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4409372880412734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4601531705946635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20953185689903603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.275509115966999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.222620415629415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7197699870450487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0101084162129537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.292074544720498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.425589880821344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7820926414291695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.821024111183835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.251669066930824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.712489371842578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31393487815504767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6051037315153938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2300031571437391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6289372872717995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8480364236139195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.204266940108533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7374378201828589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34323052955818056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2373171957816904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3141799863498505, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7672160370779664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6051037315153938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2781629897233575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2248556138199724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.204266940108533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.784464273380743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8706684323204357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.594735020174714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.229370316331716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2373171957816904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5473557726713372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5644242573509075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.931142387890523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9990606471882761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.204266940108533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7920704316418723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646956997620464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4263894290111794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1263794090039556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.018095270753792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.488097339525381, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11614716181201667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.131061206826376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4311404665423635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932411771861772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.176313446398215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.091269927519671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7777123056263093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0080632614929017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0029257232573447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3724892265685842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0101084162129537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.292074544720498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4311404665423635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4629601886875532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5717335435659874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.712489371842578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0080632614929017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4409372880412734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1408410872818524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13869756111042408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.204266940108533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5756526500274515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4263894290111794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2373171957816904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.557361104506092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6160001800923336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2096257734571534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622876526093318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.841452444916529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11614716181201667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.292074544720498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4311404665423635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932411771861772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.614421196759315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.989823635775452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4960668719809663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8662602855825202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4409372880412734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1408410872818524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20953185689903603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0101084162129537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.594735020174714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.303452746780341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.712489371842578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8934927208819907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6051037315153938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24175269839885288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1170567356485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8480364236139195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3926716245145925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.594735020174714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4263894290111794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43488918707980173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5005539476305491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9139877494073589, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5763308368513491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6132913383763494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.018705517406285, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.409489321824158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0947914678601969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.292074544720498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.253474910097671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932411771861772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8646530548202893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.712489371842578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2494529127420177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0080632614929017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4409372880412734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1408410872818524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20274428002273362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0101084162129537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0225972457851427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4470110320937812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7820926414291695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19846211085053467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7809155707470152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12044724093921255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0524517072748147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6051037315153938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8949813335396504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1170567356485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8480364236139195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0466675948536695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.170805861979162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.204266940108533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1758069524399486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4263894290111794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2373171957816904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2550472568974692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46828179898667954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9316893580213332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7924943337156254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.594735020174714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4263894290111794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2373171957816904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0976825582948986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9578755957914007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6698160051128852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.372667730431121, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1170567356485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9746863864582851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8480364236139195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.178106619333592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014919491435453805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6056047902654442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3315000714936567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9905876803768441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10315994858703842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.705562139202364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3768434971619996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1408410872818524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4167876339529142, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40453563954648275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0101084162129537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0225972457851427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4311404665423635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7820926414291695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4103192931936372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.303452746780341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.712489371842578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1586226292139226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6051037315153938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9447896308556175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1170567356485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2042465985682482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5445649762556715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.409489321824158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11614716181201667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.292074544720498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4311404665423635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12580728380303574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79265581929579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5943611394696455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2671073982437076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2844993942250628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9917463795429255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19397244223845944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7370803866590211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4815587518141382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3185598931391906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.019316788840423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3694198792903958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0101084162129537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0225972457851427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4311404665423635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7820926414291695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6439294213090171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.733262792491066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.303452746780341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5725888028087045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9927374860017406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6312349283726142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.953133694824582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7163920913004957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9447896308556175, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1170567356485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8480364236139195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4318154266880994, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23692499262934574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7559989454653209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2358703126568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028322201983843415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8294962469860276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093184040404427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48377783241298317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7982993067499052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.388956305683257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.292621137929484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9673826596292112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.035610258554651, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2617288835771697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0514362925818381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1696263272473684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.276117494301067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.87064192342163, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0787141550074293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09425516542032458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2358703126568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18290741405583372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8294962469860276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093184040404427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.511010309314364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7982993067499052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.493108071398404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.052066594090142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.292621137929484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9302001222812486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.824272068317027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8564542129958471, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7394111239071123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9163809206465685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9658225195239466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4521672347348376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.088400366395016, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1615655600903344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7559989454653209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2358703126568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18290741405583372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2283067647692665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093184040404427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6650487405430423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7982993067499052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527334365678371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.052066594090142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.752795711279616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9673826596292112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.839350510968908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8964411355791475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4664769304373346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0514362925818381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9658225195239466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9984466983106763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0339801515789957, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23692499262934574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2151594333001068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2358703126568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028322201983843415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8294962469860276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16733812326725972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48377783241298317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19209220161096374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2782008750241207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.292621137929484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9673826596292112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.035610258554651, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2617288835771697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8372167130889848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1696263272473684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.276117494301067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.82494122541454, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23692499262934574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7726050748322203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2358703126568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18290741405583372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6042435321914308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.484773346829286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1487060431757226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7982993067499052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2055589436290495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.292621137929484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8842950983226041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.373712855043033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19849533907656047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2617288835771697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8981256626547826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1696263272473684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.116750496897894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.879112160596708, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4333009893144326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7726050748322203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3015976849333748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18290741405583372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6042435321914308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.484773346829286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18188176997572564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2836419247773465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6639642776332388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4345647405034234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.292621137929484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.085869526517215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.035610258554651, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2617288835771697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.885374251700548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1696263272473684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.1986274395397585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.415715964064353, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23692499262934574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20590101300262717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2358703126568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5015016240596704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4035277860052754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093184040404427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0002142401402008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7982993067499052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.262264282343076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.052066594090142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4366000392052847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.474498827030877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.025101739575952, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04796684276133906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3684149882236939, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.113871639844017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6266486123428432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5061859655305714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.203587414107898, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23692499262934574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.338870214303177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2358703126568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028322201983843415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8294962469860276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093184040404427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48377783241298317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7982993067499052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.388956305683257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6953336420802922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9673826596292112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.016777945496038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14165743789493304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0514362925818381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1696263272473684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.547908129569627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.87064192342163, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4837852756730402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09425516542032458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9391779828900333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028322201983843415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7030759979103067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1557077032433714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2955140129504636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7982993067499052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.388956305683257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40598210879596797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.292621137929484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.81560564968929, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.0611239129625485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39712549666916225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2374436232320716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4664769304373346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0514362925818381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8152042922822903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9984466983106763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.799839773256411, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18231240792561695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6137732391506512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.548871075761452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47336253428495934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06854175094498755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5129613680536219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.084524131003578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18231240792561695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9302013896326446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.426882742650625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5708731395229982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6911370466028872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9595681277700773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2367801396893598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04317747882756487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06707500395316252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.615547376391154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8746069216272687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6226143545101048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0223646132594597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.6778719540683085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18231240792561695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8647560792639513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4589528605178965, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1711785113157083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2646678347607625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47512175048270455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5049723066597103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6511073353200615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.069966996653645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1126716683724534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6825254515339594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3782073989204857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9965169367136906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4662763746342964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.0356189231046615, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36159346034505735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13377773985192598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2875593619002803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9018034043560882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.33534358994289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5447401530062397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9839069768164468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8443739898701563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8671480894652444, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22204990906391608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919639940630204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.011016803040029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2780158407712994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.334390023042666, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2358807322500622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2744158329642772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5102833567953886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.286423127011469, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18231240792561695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18480151383693913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.737704503770282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.417336363911292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7788000594945093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0577973727787227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1293466962713619, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4595453243351688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.236347746729968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4670301812598596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4406032604290488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0304341354726185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.229629686426366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8908334551708949, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.400408251557994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.588810441864642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.284937600953884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6456656020803611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6893590905030913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.835016793068134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.600195789574329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9467363137736681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.401200271451087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8732267344515205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19453911817155634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5052361548919473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0015380546590924, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4475117508194217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3016514840955605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7408200891755976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24002897103830245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.562299658759433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9404233883185389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.309616121019603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2783027375849725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4392623407132727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6088786093606322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2299551351573696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.988940216149571, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8783114768257692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35789652054157395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0762219758439406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9621125578631943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8635569999298076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8847065027908683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9129504334287544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.310471694198489, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5958637254484149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5880085322222723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6627425932670837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.573467254120997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18231240792561695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14094526379068462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.750752144040934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4401729753716985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.806635389837772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7118763921142778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6905808008745922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3921031595516897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2449748949465003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24701932558091033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8634760589627775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.554036234283159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6403682276782598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.875933998455052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7191822055887327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5032998066662182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2970838918076977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4057630429506678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8703952901908079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.928353713721071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8998017808189758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6171432591151653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.009128943435058101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8953008975250745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40067208574060287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16781680010289013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3687863603756942, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2774020187411002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3180167705982646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17274224033457602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.162209479044924, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.154267928255357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5301938881748569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.065689409486091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8877808015067512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18231240792561695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.865237478207357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9385016446129193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3550258272083964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9309623951254239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.505641326229515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703567674679614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.406166333921467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5133045527312978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5573689767770942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6753652069652799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3904250621426395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05031111546937461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4106022538060483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4995228322804985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.352068021342082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6199687831852658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0824868957735585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40904065993111416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.569607036893813, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03044922067621514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8775404326611287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.290896282994335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6625006813657649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18705668557020638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0006325566073437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.230407251097384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.497162415715672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3701776007329154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38949315300026893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.985056173573736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.777390103269597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.267047089896286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.501356113402494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957566960157468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5431601756275295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048954239441359, enabled: true}
species:
  - id: 51
    best_fitness: 10
    last_improved: 45
    created: 44
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10027, 10028, 10032, 10035, 10037, 10042]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.40576769981857647, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8626623584586568, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0913049045744123, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6995544383281269, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8256892976635952, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7477106479521318, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2219934645367259, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.278975906431961, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4169425012676884, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2389664510234777, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4459102074638459, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3450598268295115, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8360916756682604, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.14372923027984807, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4398835913604944, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5758193794743093, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0803192667348758, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5077488318112198, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.648783100559057, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.5248779346400543, enabled: true}
  - id: 80
    best_fitness: 10
    last_improved: 86
    created: 77
    members: [10024, 10025, 10026, 10029, 10030, 10031, 10033, 10034, 10036, 10038, 10039, 10040, 10041, 10043]
    representative:
      id: 9953
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07366484302588644, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.93749448369355, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.992814364134067, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6999965020755468, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3696300342148673, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2399524008856533, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.22624823819467393, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9674877987570334, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1840319595441817, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4018879822441953, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5471414778943531, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.24170682333490048, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.25763072256794706, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.41283446319419653, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1514078557968792, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9445164015711885, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4052928937327688, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.33990937768775537, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7893767219080954, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2261811898712776, enabled: true}
  - id: 88
    best_fitness: 9.211038406661592
    last_improved: 85
    created: 84
    members: [10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13524724152994985, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.2068685387302795, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.204266940108533, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2068315320330278, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.499387439067811, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.594735020174714, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.607544773240908, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1370677962985951, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6211409115135984, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.264377891225399, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6244497085725602, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.31012881906687356, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6425083096389825, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.6888962290513287, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.1077770765007457, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.33645276409529196, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.18536801876546716, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0261866338408097, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.5219093030669635, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4869618482075668, enabled: true}
  - id: 90
    best_fitness: 10
    last_improved: 90
    created: 85
    members: [10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9986
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.23480414685284123, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.507836635206156, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.3584659908966636, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9102501378644936, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6376249774359799, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0746625406076102, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.48377783241298317, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6989234460437996, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.388956305683257, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6648060175669612, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.292621137929484, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5171892562181108, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.948207143011007, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.18231240792561695, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3328714781052333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3193201737979063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0514362925818381, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1696263272473684, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.5707096710578603, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.570851655803866, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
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
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.18506286797234137, 1.1694555610391566, 0, 77, 4, 5.7, 20, 0]
  - [1, 10, 0.14238385878299353, 1.0300646315721123, 0, 100, 6, 6, 20, 0]
  - [2, 10, 0.2018462219948404, 1.0614696837863629, 0, 200, 4, 5.7, 20, 0]
  - [3, 10, 0.5099526363692286, 1.5851788048407345, 0, 300, 7, 6, 20, 0]
  - [4, 10, 0.6870254133071686, 1.5735496867337047, 0, 400, 2, 5.7, 20, 0]
  - [5, 10, 1.0033713670305138, 2.0023661992442285, 0, 500, 3, 5.4, 20, 0]
  - [6, 10, 0.9717802004840516, 2.1079737062437873, 0, 600, 5, 5.4, 20, 0]
  - [7, 10, 0.9824085974873481, 1.8801878574545765, 0, 700, 8, 5.7, 20, 0]
  - [8, 10, 1.0986657461760962, 1.868002185804502, 0, 800, 8, 6, 20, 0]
  - [9, 10, 0.9397741751691313, 1.8517392496522234, 0, 915, 5, 6, 20, 0]
  - [10, 10, 1.5018528886244935, 2.6209282589127896, 0, 1000, 9, 6.3, 20, 0]
  - [11, 10, 1.286121360350355, 2.2734806597682713, 0, 1146, 9, 6.6, 20, 0]
  - [12, 10, 1.2830442231020873, 2.3030358131647355, 0, 1225, 8, 6.8999999999999995, 20, 0]
  - [13, 10, 1.528352387863208, 2.6210273612565604, 0, 1325, 9, 7.199999999999999, 20, 0]
  - [14, 10, 1.6231243327087903, 2.7941521494639345, 0, 1400, 6, 7.499999999999999, 20, 0]
  - [15, 10, 1.5694341146390927, 2.57515613159488, 0, 1500, 6, 7.799999999999999, 20, 0]
  - [16, 10, 1.3472433611568542, 2.431332642743979, 0, 1600, 4, 7.499999999999999, 20, 0]
  - [17, 10, 1.444049731127317, 2.3407450860499357, 0, 1700, 6, 7.799999999999999, 20, 0]
  - [18, 10, 1.3240474801651139, 2.659048453833508, 0, 1800, 5, 7.799999999999999, 20, 0]
  - [19, 10, 1.5943297917715729, 2.6095419618955176, 0, 1900, 4, 7.499999999999999, 20, 0]
  - [20, 10, 2.0445266660918717, 2.774659039519336, 0, 2000, 4, 7.199999999999999, 20, 0]
  - [21, 10, 1.9729155779727625, 2.7288249503793174, 0, 2100, 5, 7.199999999999999, 20, 0]
  - [22, 10, 1.7155806771014506, 2.6583183240673547, 0, 2200, 6, 7.499999999999999, 20, 0]
  - [23, 10, 1.5562544527503457, 2.6829759418807533, 0, 2331, 7, 7.799999999999999, 20.01, 0.01]
  - [24, 10, 1.6438413516109887, 2.708301469077478, 0, 2400, 5, 7.799999999999999, 20, 0]
  - [25, 10, 1.5404127707432655, 2.3960030041616016, 0, 2500, 6, 8.1, 20.01, 0.01]
  - [26, 10, 1.8242471747768247, 2.816817607099582, 0, 2600, 6, 8.4, 20, 0]
  - [27, 10, 1.773242978332345, 2.909869172617457, 0, 2700, 6, 8.700000000000001, 20, 0]
  - [28, 10, 1.5282309497205042, 2.509908012944237, 0, 2800, 5, 8.700000000000001, 20, 0]
  - [29, 10, 1.2941719842837345, 2.3576537072238093, 0, 2900, 3, 8.4, 20, 0]
  - [30, 10, 1.512236999476054, 2.855440599910774, 0, 3000, 3, 8.1, 20, 0]
  - [31, 10, 1.63252742024261, 2.663787709943775, 0, 3100, 4, 7.8, 20, 0]
  - [32, 10, 1.5597357530922757, 2.609193159059656, 0, 3200, 5, 7.8, 20, 0]
  - [33, 10, 1.997932492477232, 2.8678368120971283, 0, 3300, 4, 7.5, 20, 0]
  - [34, 10, 1.588823398763365, 2.644353942380949, 0, 3400, 3, 7.2, 20, 0]
  - [35, 10, 1.6181599866554766, 2.7835419895397036, 0, 3500, 3, 6.9, 20, 0]
  - [36, 10, 1.520520421538617, 2.672070414355538, 0, 3600, 3, 6.6000000000000005, 20, 0]
  - [37, 10, 1.3874411416385948, 2.431010920290887, 0, 3700, 7, 6.9, 20, 0]
  - [38, 10, 1.4663469534028977, 2.8026638258918726, 0, 3800, 5, 6.9, 20, 0]
  - [39, 10, 1.8315352000559295, 2.8761476104713664, 0, 3900, 5, 6.9, 20, 0]
  - [40, 10, 2.2161495470805237, 3.090304741424494, 0, 4015, 7, 7.2, 20, 0]
  - [41, 10, 2.85089440399944, 3.618578867019171, 0, 4100, 6, 7.5, 20, 0]
  - [42, 10, 2.460821184213111, 3.165430254459664, 0, 4200, 3, 7.2, 20, 0]
  - [43, 10, 1.5987618863831425, 2.6305487856034935, 0, 4300, 4, 6.9, 20, 0]
  - [44, 10, 1.4231453664731992, 2.5495206720103596, 0, 4400, 5, 6.9, 20.01, 0.01]
  - [45, 10, 2.4022793979349246, 2.7595697272988144, 0, 4500, 5, 6.9, 20.01, 0.01]
  - [46, 10, 1.4028575754007655, 2.450225132526264, 0, 4622, 7, 7.2, 20, 0]
  - [47, 10, 2.7403495063705834, 2.8991515144999167, 0, 4700, 6, 7.5, 20.01, 0.01]
  - [48, 10, 1.719963986690076, 2.4957528507295823, 0, 4800, 6, 7.8, 20.01, 0.01]
  - [49, 10, 1.9013290370717473, 2.746555866290544, 0, 4900, 4, 7.5, 20, 0]
  - [50, 10, 2.117691161071053, 2.8032967583229342, 0, 5000, 4, 7.2, 20, 0]
  - [51, 10, 2.551960577411114, 3.01488778274635, 0, 5100, 4, 6.9, 20, 0]
  - [52, 10, 2.0203476682841797, 3.055196370741435, 0, 5200, 6, 7.2, 20, 0]
  - [53, 10, 2.1786546911034477, 2.833684730570012, 0, 5300, 5, 7.2, 20, 0]
  - [54, 10, 1.7119757996171387, 2.4246748221305965, 0, 5400, 5, 7.2, 20, 0]
  - [55, 10, 1.910784442514739, 2.4073751769431904, 0, 5500, 5, 7.2, 20, 0]
  - [56, 10, 1.776992488291393, 2.3947134372994476, 0, 5600, 5, 7.2, 20, 0]
  - [57, 10, 1.5354828879192275, 2.2764391387764062, 0, 5700, 10, 7.5, 20, 0]
  - [58, 10, 2.376014112830314, 2.6487134987791356, 0, 5828, 8, 7.8, 20, 0]
  - [59, 10, 2.277776154067057, 2.836807691535479, 0, 5900, 8, 8.1, 20, 0]
  - [60, 10, 1.9027399600203452, 2.298575258757198, 0, 6000, 8, 8.4, 20, 0]
  - [61, 10, 1.3941771010820647, 2.45356765348124, 0, 6100, 8, 8.700000000000001, 20, 0]
  - [62, 10, 1.9892730765429985, 2.5343611677944358, 0, 6200, 6, 9.000000000000002, 20.01, 0.01]
  - [63, 10, 2.251471819837188, 2.6591634773708455, 0, 6300, 7, 9.300000000000002, 20, 0]
  - [64, 10, 2.2228475327380677, 2.475011595196602, 0, 6400, 6, 9.600000000000003, 20, 0]
  - [65, 10, 2.021511971003515, 2.6979653664505845, 0, 6521, 6, 9.900000000000004, 20.01, 0.01]
  - [66, 10, 1.8939589697323114, 2.4638889311750116, 0, 6600, 5, 9.900000000000004, 20, 0]
  - [67, 10, 1.9088050394124532, 2.347197823850983, 0, 6700, 4, 9.600000000000003, 20, 0]
  - [68, 10, 1.6829197089179626, 2.1909468023912493, 0, 6832, 5, 9.600000000000003, 20, 0]
  - [69, 10, 2.4762244106813296, 2.588153982131171, 0, 6909, 3, 9.300000000000002, 20, 0]
  - [70, 10, 1.762853132426169, 2.4591889264160374, 0, 7000, 2, 9.000000000000002, 20, 0]
  - [71, 10, 1.3877275475486106, 1.938395974510386, 0, 7100, 2, 8.700000000000001, 20, 0]
  - [72, 10, 1.4980962181596993, 2.2151921675948367, 0, 7200, 2, 8.4, 20, 0]
  - [73, 10, 1.8597289717664196, 2.716791912770227, 0, 7300, 2, 8.1, 20, 0]
  - [74, 10, 1.4236982920806887, 2.247591113156069, 0, 7400, 3, 7.8, 20, 0]
  - [75, 10, 1.2631240797428538, 2.00478723635395, 0, 7500, 5, 7.8, 20, 0]
  - [76, 10, 1.5385443867549353, 2.2328834730107285, 0, 7600, 5, 7.8, 20, 0]
  - [77, 10, 1.6428888981135927, 2.412325510682249, 0, 7700, 4, 7.5, 20, 0]
  - [78, 10, 1.64657778850573, 2.2314004137436254, 0, 7800, 5, 7.5, 20, 0]
  - [79, 10, 1.5077307485356917, 2.2095860877845244, 0, 7943, 6, 7.8, 20, 0]
  - [80, 10, 1.6188787147255719, 2.37528104446735, 0, 8000, 4, 7.5, 20, 0]
  - [81, 10, 1.7711741123745746, 2.4586555734490547, 0, 8100, 5, 7.5, 20, 0]
  - [82, 10, 1.2189728096645578, 2.270732675372978, 0, 8200, 5, 7.5, 20, 0]
  - [83, 10, 1.444896070980931, 2.275346885844821, 0, 8300, 5, 7.5, 20.01, 0.01]
  - [84, 10, 1.4425024370654536, 2.2497875321077636, 0, 8400, 5, 7.5, 20, 0]
  - [85, 10, 1.9897541571196593, 2.7307910299592986, 0, 8500, 6, 7.8, 20, 0]
  - [86, 10, 1.70431847874925, 2.570254983657171, 0, 8600, 5, 7.8, 20.01, 0.01]
  - [87, 10, 1.5440010595620641, 2.3364473854468173, 0, 8700, 6, 8.1, 20, 0]
  - [88, 10, 1.4069435882888761, 2.369648699983342, 0, 8800, 5, 8.1, 20, 0]
  - [89, 10, 1.7018012608367772, 2.6551395094789196, 0, 8900, 5, 8.1, 20, 0]
  - [90, 10, 1.5650349599445876, 2.499833051928441, 0, 9000, 4, 7.8, 20, 0]
  - [91, 10, 1.3684232707227624, 2.32281208899766, 0, 9100, 5, 7.8, 20, 0]
  - [92, 10, 1.6898392467466912, 2.3604270834035423, 0, 9200, 5, 7.8, 20, 0]
  - [93, 10, 1.5671382731236658, 2.4824388866809364, 0, 9300, 8, 8.1, 20, 0]
  - [94, 10, 1.6151375116299282, 2.5898096449722807, 0, 9400, 6, 8.4, 20, 0]
  - [95, 10, 1.1961157376209322, 2.2435527270566786, 0, 9500, 7, 8.700000000000001, 20, 0]
  - [96, 10, 1.0706128197481244, 2.174862180425851, 0, 9600, 5, 8.700000000000001, 20, 0]
  - [97, 10, 1.5060541673996408, 2.3552448133479182, 0, 9700, 4, 8.4, 20, 0]
  - [98, 10, 1.6382328767652543, 2.477956274407279, 0, 9800, 6, 8.700000000000001, 20, 0]
  - [99, 10, 1.519776599577089, 2.369845827959742, 0, 9900, 5, 8.700000000000001, 20, 0]
# checksum cd8806dc82966754
